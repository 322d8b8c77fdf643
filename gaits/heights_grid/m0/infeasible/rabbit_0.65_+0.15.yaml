format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50554320480556092
  theta_minus: 0.42603683805774123
bezier:
  degree: 5
  coefficients:
    q31: [-1.4214461552252824, -2.4389584146834533, -0.2639465638246683, 0.12765063454236786, 0.54003425325867405, 0.062906152174334706]
    q32: [0.062906152174334706, -0.72207159148943889, 1.4999999999978437, -1.4999999999936808, -1.5, -1.4214461552252824]
    q41: [1.2000012, 1.760667032547808, 0, 1.7622034659908097, 2.7752394566454841e-12, 0.094456670927369715]
    q42: [0.094456670927369715, 0.25947824516790075, 1.8, 1.8, 1.6575339710826269, 1.2000012]
properties:
  dtheta_plus: 0.68874958830103161
  step_length: 0.64999999999999991
  step_height: 0.14999999999999999
  step_duration: 515475.07892562094
  speed: 1.2609726960123126e-06
  max_abs_torque: 94.610768688921326
  min_normal_force_mg: 0.57303903002247147
  max_friction_ratio: 0.67735870836192658
  swing_clearance_mid: 0.14949091489209695
  cost_of_transport: 0.9563881860358513
  torque_cost: 5119354339.8871469
  zero_dynamics_eigenvalue: 0.32110924785182821
  impact_friction_ratio: 0.13555865870347486
  liftoff_velocity: 0.090998416723360259
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 12104.2
  max_constraint_violation: 0.158496
  feasible: false
  evaluations: 2055
  seconds: 0.350569
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -0.158496
  constraint.eigenvalue: -0.578891
  constraint.phase_velocity: 0.000176191
  constraint.torque_q31: -0.25557
  constraint.torque_q32: -0.746742
  constraint.torque_q41: -0.496051
  constraint.torque_q42: -0.972239
  constraint.normal_force: -0.318076
  constraint.friction+: 0.0905854
  constraint.friction-: 0.119199
  constraint.torso: 0.0287343
  constraint.reach: 1.29138e-05
  constraint.clearance: 0.0286337
  constraint.corner_current_back: -2.77042
  constraint.corner_target_near: -3.20216
  constraint.clearance_mid: -1.98982
  constraint.swing_descent: -15.2397
  constraint.impact_friction+: -0.361138
  constraint.impact_friction-: -0.629798
  constraint.liftoff: -0.0929684
  constraint.speed_min: -0.449306
