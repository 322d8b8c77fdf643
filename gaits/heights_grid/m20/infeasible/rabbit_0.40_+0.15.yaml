format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.41920840148020233
  theta_minus: 0.17254232554864857
bezier:
  degree: 5
  coefficients:
    q31: [-1.3450209572676184, -2.4347475944682233, -0.55413550609610851, -0.88692489534143826, -0.024086069851311981, -0.45251462538133136]
    q32: [-0.45251462538133136, -1.6298636148648833, 1.5, -1.5, -1.4999999999948359, -1.3450209572676184]
    q41: [1.2000012, 2.214669745804617, 3.5163382622327433e-12, 1.8, 2.8047286715349173e-12, 0.59848999028512728]
    q42: [0.59848999028512728, 2.0520828896968708, 1.7999999999998544, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.14866474688980674
  step_length: 0.39999999999999991
  step_height: 0.14999999999999999
  step_duration: 540466.00322595926
  speed: 7.4010205565652757e-07
  max_abs_torque: 107.94135531293533
  min_normal_force_mg: 0.89240023547761149
  max_friction_ratio: 0.26228796226018064
  swing_clearance_mid: 0.29763715030212612
  cost_of_transport: 1.2324303733206916
  torque_cost: 8310517372.0712128
  zero_dynamics_eigenvalue: 0.29345652245673814
  impact_friction_ratio: 0.0039437738036794262
  liftoff_velocity: 0.03037191943985823
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 35609.5
  max_constraint_violation: 0.592845
  feasible: false
  evaluations: 527
  seconds: 0.110259
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
  settings.step_height: 0.15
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
  constraint.periodicity: -0.592845
  constraint.eigenvalue: -0.606543
  constraint.phase_velocity: -0.0165405
  constraint.torque_q31: 0.00104599
  constraint.torque_q32: -0.709099
  constraint.torque_q41: 0.100806
  constraint.torque_q42: -0.979129
  constraint.normal_force: 4.51033e-06
  constraint.friction+: 0.000947959
  constraint.friction-: -0.142483
  constraint.torso: -1.71872e-06
  constraint.clearance: 0.000266422
  constraint.corner_current_back: -4.05033
  constraint.corner_target_near: -0.648144
  constraint.clearance_mid: -4.95274
  constraint.swing_descent: -18.9738
  constraint.impact_friction+: -0.50394
  constraint.impact_friction-: -0.496052
  constraint.liftoff: -0.0823387
  constraint.speed_min: 0.0499373
