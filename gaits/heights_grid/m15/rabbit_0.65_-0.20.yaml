format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15485111166489934
  theta_minus: 0.72968656544511168
bezier:
  degree: 5
  coefficients:
    q31: [-0.1112738560292445, 0.1170415977984344, 0.14618213171937622, 0.37528585037515055, 0.53333410716835061, 0.67604407882944639]
    q32: [0.67604407882944639, 0.56522719635360019, -0.14463744657072655, -0.5699649638737575, -0.49317483782819194, -0.1112738560292445]
    q41: [0.11769317499496784, -0.037238096613513322, 0, 0, 0.16330580901500252, 0.31213265949760804]
    q42: [0.31213265949760804, 0.70869694815537654, 1.8, 1.7999999999999998, 1.3850340138604293, 0.11769317499496784]
properties:
  dtheta_plus: 1.338818423656174
  step_length: 0.65000000000000013
  step_height: -0.20000000000000001
  step_duration: 0.58107595561761471
  speed: 1.1186145179748961
  max_abs_torque: 43.880194769454839
  min_normal_force_mg: 0.19708574426768077
  max_friction_ratio: 0.41467568535535687
  swing_clearance_mid: 0.25311267280793226
  cost_of_transport: 0.21415235353114537
  torque_cost: 151.58309954946353
  zero_dynamics_eigenvalue: 0.30575942546062751
  impact_friction_ratio: 0.25555149752809964
  liftoff_velocity: 0.78385530956351002
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 151.583
  max_constraint_violation: 6.5307e-06
  feasible: true
  evaluations: 511
  seconds: 0.0822048
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.2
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
  constraint.periodicity: -5.30462e-06
  constraint.eigenvalue: -0.594241
  constraint.phase_velocity: -28.8715
  constraint.torque_q31: -0.995363
  constraint.torque_q32: -0.996248
  constraint.torque_q41: -0.996399
  constraint.torque_q42: -0.914423
  constraint.normal_force: 6.5307e-06
  constraint.friction+: -0.0372295
  constraint.friction-: -0.14503
  constraint.torso: -0.829294
  constraint.clearance: -2.25838e-07
  constraint.corner_previous_front: -0.0573674
  constraint.corner_current_front: -3.87845
  constraint.clearance_mid: -4.06225
  constraint.swing_descent: -4.29031
  constraint.impact_friction+: -0.732026
  constraint.impact_friction-: -0.236837
  constraint.liftoff: -0.266394
  constraint.speed_min: -2.72873
