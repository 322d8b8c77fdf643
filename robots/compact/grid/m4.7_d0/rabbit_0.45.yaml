format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.35137479836009744
  theta_minus: 0.35291624125811361
bezier:
  degree: 5
  coefficients:
    q31: [-0.77407570197214293, -0.67262995008298954, -0.22810046085554803, -0.27718221405671867, -0.45957048244052418, -0.063095624594730282]
    q32: [-0.063095624594730282, 0.24075855521064854, 0.67366872366008923, -1.2725083154140182, -1.2270714426857956, -0.77407570197214293]
    q41: [0.19203056668470189, 0.32011416545559246, 0, 0, 0.48732973915847616, 0.17977613437482767]
    q42: [0.17977613437482767, -0.12450432890132415, 0, 1.5136919727660536, 0.97546154187543976, 0.19203056668470189]
properties:
  dtheta_plus: 1.442610832460387
  step_length: 0.45333333333333325
  step_duration: 0.8291336460105565
  speed: 0.54675544227952055
  max_abs_torque: 34.720687521909781
  min_normal_force_mg: 0.76586512372765181
  max_friction_ratio: 0.40410369886051617
  swing_clearance_mid: 0.050056409303789962
  cost_of_transport: 0.14056976977191407
  torque_cost: 346.35384933560277
  zero_dynamics_eigenvalue: 0.61518859474738774
  impact_friction_ratio: 0.35956089016306986
  liftoff_velocity: 0.45127032935057582
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0 m) (step 0.453333 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 346.352
  max_constraint_violation: 3.64568e-06
  feasible: true
  evaluations: 736
  seconds: 0.236433
  nlopt_status: 3
  settings.step_length: 0.453333
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.041
  settings.clearance_floor: 0.049
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.64568e-06
  constraint.eigenvalue: -0.284811
  constraint.phase_velocity: -5.3846
  constraint.torque_q31: -0.946421
  constraint.torque_q32: -0.988733
  constraint.torque_q41: -0.993895
  constraint.torque_q42: -0.997585
  constraint.normal_force: -0.565864
  constraint.friction+: -0.15003
  constraint.friction-: -0.325753
  constraint.clearance: 8.13147e-07
  constraint.clearance_mid: -0.220888
  constraint.swing_descent: -1.81302
  constraint.impact_friction+: -0.902965
  constraint.impact_friction-: -0.226258
  constraint.liftoff: -0.212524
