format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36247022997354988
  theta_minus: 0.28954644289788706
bezier:
  degree: 5
  coefficients:
    q31: [-0.99650191403276756, -1.1992608754594412, -0.43367073006392171, 0.39085891010262902, -0.13463134761038301, -0.080755508402329812]
    q32: [-0.080755508402329812, -0.29445572935305742, -0.091329405450388104, -0.79022618766266506, -1.5, -0.99650191403276756]
    q41: [0.58361779267493608, 0.74768598761254323, 1.5520896743939263e-16, 7.954719577632756e-19, 1.7007066328150745e-17, 0.056158327156934612]
    q42: [0.056158327156934612, 0.21844666700202148, 1.8, 1.7999999999999992, 1.7999999999999994, 0.58361779267493608]
properties:
  dtheta_plus: 0.73869954214110845
  step_length: 0.50000000000000011
  step_height: 0.050000000000000003
  step_duration: 1.3064854869501166
  speed: 0.38270612647003771
  max_abs_torque: 61.932123760217031
  min_normal_force_mg: 0.95825673960282542
  max_friction_ratio: 0.40154834938391043
  swing_clearance_mid: 0.22665997293048878
  cost_of_transport: 0.33307347656700226
  torque_cost: 2335.1228731277661
  zero_dynamics_eigenvalue: 0.53152021910326763
  impact_friction_ratio: 0.29079513570826304
  liftoff_velocity: 0.26394093893856418
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2335.11
  max_constraint_violation: 6.31971e-06
  feasible: true
  evaluations: 615
  seconds: 0.144418
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.05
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
  constraint.periodicity: -6.31971e-06
  constraint.eigenvalue: -0.36848
  constraint.phase_velocity: -0.928539
  constraint.torque_q31: -0.830238
  constraint.torque_q32: -0.956072
  constraint.torque_q41: -0.901239
  constraint.torque_q42: -0.981177
  constraint.normal_force: -0.758254
  constraint.friction+: -0.0943408
  constraint.friction-: -0.404602
  constraint.torso: -0.296481
  constraint.reach: -0.4
  constraint.clearance: -3.35989e-07
  constraint.corner_current_back: -4.2994
  constraint.corner_target_near: -2.11259e-07
  constraint.clearance_mid: -3.5332
  constraint.swing_descent: -10.1943
  constraint.impact_friction+: -0.759341
  constraint.impact_friction-: -0.200884
  constraint.liftoff: -0.224462
  constraint.speed_min: -0.27576
