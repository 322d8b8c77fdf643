format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27109250113689709
  theta_minus: 0.30178352289715493
bezier:
  degree: 5
  coefficients:
    q31: [-0.55404839022731689, -0.41237863429623356, -0.16916879669908469, 0.094889443884588059, -0.016921930037235251, 0.13572298635389221]
    q32: [0.13572298635389221, 0.15154693986480927, 0.36072987355205632, -0.74110885488959044, -0.94991088509208199, -0.55404839022731689]
    q41: [0.27108758925523779, 0.17190646263674747, 3.426441064966502e-17, 5.3547552184485195e-17, 0, 0.037296884160923589]
    q42: [0.037296884160923589, 0.15238447795993243, 1.5265159934622413e-18, 1.8, 1.1956453523705453, 0.27108758925523779]
properties:
  dtheta_plus: 0.94903096579665513
  step_length: 0.44999999999999996
  step_duration: 0.96596354921947025
  speed: 0.4658560878033281
  max_abs_torque: 25.984828503365769
  min_normal_force_mg: 0.79841361679671152
  max_friction_ratio: 0.43545927885268165
  swing_clearance_mid: 0.080619819411889171
  cost_of_transport: 0.1508439705276213
  torque_cost: 283.68602721988265
  zero_dynamics_eigenvalue: 0.62528829052372759
  impact_friction_ratio: 0.3764406074190193
  liftoff_velocity: 0.43978952875558125
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.21 m) (step 0.45 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 283.684
  max_constraint_violation: 3.08835e-06
  feasible: true
  evaluations: 602
  seconds: 0.335993
  nlopt_status: 3
  settings.step_length: 0.45
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.08835e-06
  constraint.eigenvalue: -0.274712
  constraint.phase_velocity: -2.52582
  constraint.torque_q31: -0.96999
  constraint.torque_q32: -0.973005
  constraint.torque_q41: -0.991604
  constraint.torque_q42: -0.993247
  constraint.normal_force: -0.598412
  constraint.friction+: -0.131371
  constraint.friction-: -0.462042
  constraint.clearance: -0.0257283
  constraint.clearance_mid: -0.612396
  constraint.swing_descent: -3.32174
  constraint.impact_friction+: -0.913836
  constraint.impact_friction-: -0.209226
  constraint.liftoff: -0.314916
