format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.091337760244126556
  theta_minus: 0.50232478454029006
bezier:
  degree: 5
  coefficients:
    q31: [-0.021175148876762487, 0.16532626266358325, -0.075229029126712504, 0.33889152405074985, 0.13006925095757887, 0.069941523684093274]
    q32: [0.069941523684093274, -0.11034032819000815, -0.88542354165605008, -0.30103443313424122, -0.27899140143342194, -0.021175148876762487]
    q41: [0.10708939498176503, -0.1777565384929338, 7.42810506178334e-18, 0.26969888059725244, 0.79499128869164448, 1.1121811394288867]
    q42: [1.1121811394288867, 1.5244914297418009, 1.8, 1.8, 1.1084377682131401, 0.10708939498176503]
properties:
  dtheta_plus: 0.60554749975870303
  step_length: 0.40000000000000008
  step_height: -0.20000000000000001
  step_duration: 0.7046541603037676
  speed: 0.5676543509337475
  max_abs_torque: 32.356332812741606
  min_normal_force_mg: 0.19978843101635463
  max_friction_ratio: 0.28449156806516174
  swing_clearance_mid: 0.24307837073655866
  cost_of_transport: 0.39226728957685658
  torque_cost: 354.93254083796205
  zero_dynamics_eigenvalue: 0.21851533239883028
  impact_friction_ratio: 0.14345227042332304
  liftoff_velocity: 0.63197190262730152
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 354.932
  max_constraint_violation: 7.6031e-06
  feasible: true
  evaluations: 766
  seconds: 0.137187
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.2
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
  constraint.periodicity: -2.71914e-06
  constraint.eigenvalue: -0.681485
  constraint.phase_velocity: -4.38988
  constraint.torque_q31: -0.991456
  constraint.torque_q32: -0.989874
  constraint.torque_q41: -0.98677
  constraint.torque_q42: -0.95347
  constraint.normal_force: 7.6031e-06
  constraint.friction+: -0.107632
  constraint.friction-: -0.0431003
  constraint.torso: -0.775547
  constraint.reach: -0.4
  constraint.clearance: -1.1876e-06
  constraint.corner_previous_front: -0.107079
  constraint.corner_current_front: -3.77045
  constraint.clearance_mid: -3.86157
  constraint.swing_descent: -7.64719
  constraint.impact_friction+: -0.636932
  constraint.impact_friction-: -0.352935
  constraint.liftoff: -0.286162
  constraint.speed_min: -0.892185
