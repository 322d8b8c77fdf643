format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40380700517282547
  theta_minus: 0.3467454650857294
bezier:
  degree: 5
  coefficients:
    q31: [-1.1928823847519898, -1.867162750851854, -0.7812990739014255, 0.6357379594770346, 0.29215166934365577, -0.005605512535132029]
    q32: [-0.005605512535132029, -0.58374720224014776, 0.86605264558736805, -1.4119089350957081, -1.5, -1.1928823847519898]
    q41: [0.96548403071552225, 1.3152817659551392, 8.4703294725430034e-20, 0, 1.1753598582690122e-16, 0.0920352267989165]
    q42: [0.0920352267989165, 0.26015679328222596, 1.8, 0.11209528066808255, 1.8, 0.96548403071552225]
properties:
  dtheta_plus: 0.63316919838021601
  step_length: 0.54999999999999993
  step_height: 0.10000000000000001
  step_duration: 1.3796395740575604
  speed: 0.3986548446000529
  max_abs_torque: 102.30692734825755
  min_normal_force_mg: 0.92690095229115965
  max_friction_ratio: 0.39791708219774824
  swing_clearance_mid: 0.088457247833878871
  cost_of_transport: 0.56407889073350426
  torque_cost: 5905.8937594608451
  zero_dynamics_eigenvalue: 0.44856843683606967
  impact_friction_ratio: 0.044937285424150313
  liftoff_velocity: 0.11465385070490033
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5905.89
  max_constraint_violation: 3.52759e-06
  feasible: true
  evaluations: 7509
  seconds: 1.85137
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.speed_min: 0.3
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.52759e-06
  constraint.eigenvalue: -0.451432
  constraint.phase_velocity: -1.70242
  constraint.torque_q31: -0.803983
  constraint.torque_q32: -0.828287
  constraint.torque_q41: -0.53481
  constraint.torque_q42: -0.975586
  constraint.normal_force: -0.7269
  constraint.friction+: -0.13936
  constraint.friction-: -0.174362
  constraint.torso: 1.07617e-08
  constraint.clearance: -1.10502e-09
  constraint.corner_current_back: -1.37525
  constraint.corner_target_near: -2.571
  constraint.clearance_mid: -0.769145
  constraint.swing_descent: -16.725
  constraint.impact_friction+: -0.454604
  constraint.impact_friction-: -0.544388
  constraint.liftoff: -0.129918
  constraint.speed_min: -0.328932
