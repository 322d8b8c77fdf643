format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12803471165926389
  theta_minus: 0.40648391906816916
bezier:
  degree: 5
  coefficients:
    q31: [-0.10405218189483113, 0.088657306637410824, -0.019891958203282441, 0.18701208284487697, 0.16245996044962596, 0.14271631800242029]
    q32: [0.14271631800242029, -0.010218489210085918, -0.65571817550884126, -0.70065370673105964, -0.39116380371701875, -0.10405218189483113]
    q41: [0.10823163411868084, -0.076936812448362063, 3.9692096257234522e-18, 3.1538974005993354e-17, 0.37362361407511291, 0.68373189577904414]
    q42: [0.68373189577904414, 1.1384723673072159, 1.7999999999999994, 1.8, 0.96107175710054127, 0.10823163411868084]
properties:
  dtheta_plus: 0.84169704699677905
  step_length: 0.39999999999999991
  step_height: -0.10000000000000001
  step_duration: 0.61134504564922376
  speed: 0.65429498913369954
  max_abs_torque: 14.433179199463602
  min_normal_force_mg: 0.19020422517509161
  max_friction_ratio: 0.28807588777390342
  swing_clearance_mid: 0.22096148914665487
  cost_of_transport: 0.20338175589361712
  torque_cost: 121.39494398141962
  zero_dynamics_eigenvalue: 0.36332302213356588
  impact_friction_ratio: 0.19377822892341395
  liftoff_velocity: 0.74868596259212439
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 121.394
  max_constraint_violation: 7.56514e-06
  feasible: true
  evaluations: 833
  seconds: 0.135757
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.1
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
  constraint.periodicity: -7.56514e-06
  constraint.eigenvalue: -0.536677
  constraint.phase_velocity: -7.90663
  constraint.torque_q31: -0.998414
  constraint.torque_q32: -0.993185
  constraint.torque_q41: -0.990742
  constraint.torque_q42: -0.992349
  constraint.normal_force: 4.49906e-06
  constraint.friction+: -0.0589997
  constraint.friction-: -0.133682
  constraint.torso: -0.869836
  constraint.reach: -0.4
  constraint.clearance: -1.12353e-07
  constraint.corner_previous_front: -0.195786
  constraint.corner_current_front: -3.31897
  constraint.clearance_mid: -3.41923
  constraint.swing_descent: -5.66469
  constraint.impact_friction+: -0.681108
  constraint.impact_friction-: -0.300629
  constraint.liftoff: -0.40672
  constraint.speed_min: -1.181
