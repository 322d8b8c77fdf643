format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29591984925987702
  theta_minus: 0.22514055655525764
bezier:
  degree: 5
  coefficients:
    q31: [-0.97006860380086746, -0.94885487391809997, -0.56825789630636481, 0.32961547988053252, -0.20911138786820316, -0.20727330459404816]
    q32: [-0.20727330459404816, -0.37467971268213562, -0.73684008281132995, -0.89755336007499686, -1.4999970550948645, -0.97006860380086746]
    q41: [0.62841433742012875, 0.53298757239237471, 1.1031943064985161e-18, 9.9451189483394625e-19, 7.0647076065981402e-18, 0.14494455063675951]
    q42: [0.14494455063675951, 0.37909165894227626, 1.8, 1.8, 1.8, 0.62841433742012875]
properties:
  dtheta_plus: 0.75482388823073032
  step_length: 0.40000000000000013
  step_height: 0.050000000000000003
  step_duration: 1.071153312266548
  speed: 0.37342927050620306
  max_abs_torque: 40.018931652439051
  min_normal_force_mg: 0.46399012758736002
  max_friction_ratio: 0.56448378672707833
  swing_clearance_mid: 0.2135791473791237
  cost_of_transport: 0.29305429478092143
  torque_cost: 958.9490394196954
  zero_dynamics_eigenvalue: 0.49988429294927267
  impact_friction_ratio: 0.18830890541276404
  liftoff_velocity: 0.40079590603553272
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 958.95
  max_constraint_violation: 7.87473e-07
  feasible: true
  evaluations: 580
  seconds: 0.0971585
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.05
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
  constraint.periodicity: 7.87473e-07
  constraint.eigenvalue: -0.400116
  constraint.phase_velocity: -1.8244
  constraint.torque_q31: -0.943429
  constraint.torque_q32: -0.928822
  constraint.torque_q41: -0.950613
  constraint.torque_q42: -0.966771
  constraint.normal_force: -0.26399
  constraint.friction+: -0.0164794
  constraint.friction-: -0.438541
  constraint.clearance: 7.50476e-07
  constraint.corner_current_back: -4.1868
  constraint.corner_target_near: -0.178756
  constraint.clearance_mid: -3.27158
  constraint.swing_descent: -13.9154
  constraint.impact_friction+: -0.774693
  constraint.impact_friction-: -0.40458
  constraint.liftoff: -0.374502
