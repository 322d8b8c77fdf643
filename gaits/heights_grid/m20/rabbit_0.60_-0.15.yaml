format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17545740352340733
  theta_minus: 0.62648661863163957
bezier:
  degree: 5
  coefficients:
    q31: [-0.16237297637587872, 0.068876612683477861, 0.076153884615589446, 0.21248163919327701, 0.38029789558263755, 0.50741487169259947]
    q32: [0.50741487169259947, 0.37886039102289226, -0.28259319202726574, -0.79310335701774881, -0.57356426339223066, -0.16237297637587872]
    q41: [0.11598302581145212, -0.058938209704664041, 1.7983515321833661e-17, 2.4557807864062216e-17, 0.18468344664956743, 0.38029537398458951]
    q42: [0.38029537398458951, 0.82336255230524702, 1.8, 1.8, 1.2859071149233385, 0.11598302581145212]
properties:
  dtheta_plus: 1.2022290668327227
  step_length: 0.59999999999999987
  step_height: -0.14999999999999999
  step_duration: 0.62564377972206164
  speed: 0.95901217185687693
  max_abs_torque: 37.092018059138397
  min_normal_force_mg: 0.19328474381940777
  max_friction_ratio: 0.41005053726733082
  swing_clearance_mid: 0.23679765668070882
  cost_of_transport: 0.20202348432968226
  torque_cost: 127.71438820201674
  zero_dynamics_eigenvalue: 0.32182465527359816
  impact_friction_ratio: 0.25737542696637128
  liftoff_velocity: 0.77924900371645955
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 127.714
  max_constraint_violation: 9.24117e-06
  feasible: true
  evaluations: 562
  seconds: 0.103454
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.15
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
  constraint.periodicity: -7.10739e-06
  constraint.eigenvalue: -0.578175
  constraint.phase_velocity: -19.2007
  constraint.torque_q31: -0.99592
  constraint.torque_q32: -0.993389
  constraint.torque_q41: -0.997189
  constraint.torque_q42: -0.938852
  constraint.normal_force: 9.24117e-06
  constraint.friction+: -0.0276885
  constraint.friction-: -0.154011
  constraint.torso: -0.88154
  constraint.clearance: -3.47934e-07
  constraint.corner_previous_front: -0.112921
  constraint.corner_current_front: -3.74488
  constraint.clearance_mid: -3.73595
  constraint.swing_descent: -3.94656
  constraint.impact_friction+: -0.733472
  constraint.impact_friction-: -0.234967
  constraint.liftoff: -0.292536
  constraint.speed_min: -2.19673
