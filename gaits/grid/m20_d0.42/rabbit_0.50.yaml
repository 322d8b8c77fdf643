format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30672920883121313
  theta_minus: 0.33164894923369104
bezier:
  degree: 5
  coefficients:
    q31: [-0.56264599876047017, -0.47304602934930251, 0.0080234500724033157, -0.017293875746375677, -0.0097382717516529514, 0.18998686203912976]
    q32: [0.18998686203912976, 0.17515743542742451, 0.78252479477812686, -0.93316387996052985, -1.0184062829956251, -0.56264599876047017]
    q41: [0.25802131953433305, 0.26114351692985227, 1.8325040057641938e-16, 8.2342310034039201e-18, 0, 0.029511914064941445]
    q42: [0.029511914064941445, 0.2063331229218856, 0, 1.8, 1.2094541988471732, 0.25802131953433305]
properties:
  dtheta_plus: 0.87892214165068816
  step_length: 0.49999999999999989
  step_duration: 1.176695750435899
  speed: 0.42491867571951225
  max_abs_torque: 39.993547166142648
  min_normal_force_mg: 0.59204275877747914
  max_friction_ratio: 0.59994986943355133
  swing_clearance_mid: 0.091150561458954393
  cost_of_transport: 0.20874178278135547
  torque_cost: 749.14586707694923
  zero_dynamics_eigenvalue: 0.57402733042851461
  impact_friction_ratio: 0.36990317924838795
  liftoff_velocity: 0.41367928177325913
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.42 m) (step 0.5 m, degree 5, started from the neighbouring load's rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 749.14
  max_constraint_violation: 5.70658e-06
  feasible: true
  evaluations: 481
  seconds: 0.248533
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -5.70658e-06
  constraint.eigenvalue: -0.325973
  constraint.phase_velocity: -0.971356
  constraint.torque_q31: -0.929341
  constraint.torque_q32: -0.948691
  constraint.torque_q41: -0.9799
  constraint.torque_q42: -0.987582
  constraint.normal_force: -0.392037
  constraint.friction+: -2.67504e-05
  constraint.friction-: -0.656928
  constraint.clearance: -0.0712419
  constraint.clearance_mid: -0.823011
  constraint.swing_descent: -3.27024
  constraint.impact_friction+: -0.909664
  constraint.impact_friction-: -0.215806
  constraint.liftoff: -0.245107
