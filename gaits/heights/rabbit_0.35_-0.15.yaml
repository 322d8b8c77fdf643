format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.095945596476436662
  theta_minus: 0.40179780763871742
bezier:
  degree: 5
  coefficients:
    q31: [-0.034307791784536551, 0.18134263661526123, 0.074006115521935839, 0.21029448988261012, 0.08617818512432017, 0.035282685549783727]
    q32: [0.035282685549783727, -0.054280791524578292, -0.61493288676689695, -0.47427478722713395, -0.26378102204861353, -0.034307791784536551]
    q41: [0.15647135953414193, -0.097572615935715867, 0, 0.30499453628656986, 0.7192002366695962, 1.0127772130958097]
    q42: [1.0127772130958097, 1.3277997111883033, 1.8, 1.8, 0.93866148711541086, 0.15647135953414193]
properties:
  dtheta_plus: 0.71329926927682252
  step_length: 0.35000000000000003
  step_height: -0.14999999999999999
  step_duration: 0.61969376084738748
  speed: 0.56479510060162574
  max_abs_torque: 13.237884018963166
  min_normal_force_mg: 0.19934150514344579
  max_friction_ratio: 0.22469567321265438
  swing_clearance_mid: 0.22634849955826333
  cost_of_transport: 0.2617585542072447
  torque_cost: 170.26549066080173
  zero_dynamics_eigenvalue: 0.26907702556354329
  impact_friction_ratio: 0.17669320339602362
  liftoff_velocity: 0.66880587906310407
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 170.266
  max_constraint_violation: 1.50683e-06
  feasible: true
  evaluations: 818
  seconds: 0.130162
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.15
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
  constraint.periodicity: 4.33429e-07
  constraint.eigenvalue: -0.630923
  constraint.phase_velocity: -5.73572
  constraint.torque_q31: -0.997698
  constraint.torque_q32: -0.992491
  constraint.torque_q41: -0.994672
  constraint.torque_q42: -0.992212
  constraint.normal_force: 1.50683e-06
  constraint.friction+: -0.0923476
  constraint.friction-: -0.130991
  constraint.clearance: -1.24159e-09
  constraint.corner_previous_front: -0.167744
  constraint.corner_current_front: -3.14749
  constraint.clearance_mid: -3.52697
  constraint.swing_descent: -8.23447
  constraint.impact_friction+: -0.764846
  constraint.impact_friction-: -0.41685
  constraint.liftoff: -0.352961
