format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37520793928319696
  theta_minus: 0.203887502932663
bezier:
  degree: 5
  coefficients:
    q31: [-1.257279082562837, -2.030756517785997, -0.81072833278448897, 0.39991258217774334, 0.2256049532334537, -0.29942263275479036]
    q32: [-0.29942263275479036, -1.1549843104093556, 1.4999999999931559, -1.4999999999957982, -1.4999999999936322, -1.257279082562837]
    q41: [1.2000012, 1.6207488574774733, 0, 0, 1.3551989391791253e-12, 0.44247918481562637]
    q42: [0.44247918481562637, 1.090697819069808, 1.7999999999903349, 1.799999999999363, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.28655887477933251
  step_length: 0.39999999999999991
  step_height: 0.14999999999999999
  step_duration: 454590.54251622019
  speed: 8.7991271834637338e-07
  max_abs_torque: 120.64199092642866
  min_normal_force_mg: 1.1410707659143267
  max_friction_ratio: 0.28206647943027496
  swing_clearance_mid: 0.32589470606586068
  cost_of_transport: 1.0844252358127842
  torque_cost: 2953502123.2533522
  zero_dynamics_eigenvalue: 0.42590491500361005
  impact_friction_ratio: 0.24258227716013575
  liftoff_velocity: 0.046096812135159287
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 23770.4
  max_constraint_violation: 0.300633
  feasible: false
  evaluations: 1035
  seconds: 0.203544
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -0.300633
  constraint.eigenvalue: -0.474095
  constraint.phase_velocity: -0.360435
  constraint.torque_q31: -2.34143e-06
  constraint.torque_q32: -0.678166
  constraint.torque_q41: 0.00931056
  constraint.torque_q42: -0.975988
  constraint.normal_force: -0.402692
  constraint.friction+: -0.0391674
  constraint.friction-: -0.190467
  constraint.torso: -9.14635e-07
  constraint.reach: 1.13007e-06
  constraint.clearance: 0.0590305
  constraint.corner_current_back: -4.9554
  constraint.corner_target_near: -2.43387
  constraint.clearance_mid: -5.51789
  constraint.swing_descent: -22.3205
  constraint.impact_friction+: -0.250162
  constraint.impact_friction-: -0.721653
  constraint.liftoff: -0.107424
  constraint.speed_min: 0.0345931
