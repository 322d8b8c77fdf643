format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50639795050472558
  theta_minus: 0.42460774692828196
bezier:
  degree: 5
  coefficients:
    q31: [-1.7041737669652119, -3.5143476479924081, -1.1302895181641621, 0.7628427060419195, 0.89391611133183069, -0.21859447725819325]
    q32: [-0.21859447725819325, -1.8449480626031343, 0.60239229445594766, -1.4960144811027229, -1.4751034755116408, -1.7041737669652119]
    q41: [1.195551791621293, 1.6777469705316266, 0.0059583395492204295, 0.16277639575726044, 2.3063867284169904e-18, 0.086404607073270745]
    q42: [0.086404607073270745, 0.23448630498210596, 1.755147305421916, 1.7874494655151258, 1.1501250566632517, 1.195551791621293]
properties:
  dtheta_plus: 0.58580874676322015
  step_length: 0.65000000000000002
  step_height: 0.14999999999999999
  step_duration: 1.3421048583718582
  speed: 0.48431387156181793
  max_abs_torque: 83.871657300982832
  min_normal_force_mg: 0.52981234110314912
  max_friction_ratio: 0.43243093108763331
  swing_clearance_mid: 0.17672623005443305
  cost_of_transport: 0.92083720519233947
  torque_cost: 6586.3403403525626
  zero_dynamics_eigenvalue: 0.31493386093792231
  impact_friction_ratio: 0.43080692807290377
  liftoff_velocity: 0.10681736937717892
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:16:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6586.33
  max_constraint_violation: 2.00096e-06
  feasible: true
  evaluations: 5293
  seconds: 0.835364
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -2.00096e-06
  constraint.eigenvalue: -0.585066
  constraint.phase_velocity: -7.57932
  constraint.torque_q31: -0.688551
  constraint.torque_q32: -0.924371
  constraint.torque_q41: -0.720455
  constraint.torque_q42: -0.982359
  constraint.normal_force: -0.329812
  constraint.friction+: -0.372991
  constraint.friction-: -0.183257
  constraint.clearance: -3.74219e-05
  constraint.corner_current_back: -3.21764
  constraint.corner_target_near: -4.30213
  constraint.clearance_mid: -2.53452
  constraint.swing_descent: -19.9573
  constraint.impact_friction+: -0.155387
  constraint.impact_friction-: -0.946693
  constraint.liftoff: -0.135422
