format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25604451088639618
  theta_minus: 0.45082487239728641
bezier:
  degree: 5
  coefficients:
    q31: [-0.39923615683249158, -0.22619862873657473, -0.035591499900764281, 0.15871401971736018, 0.23322049594748753, 0.38552687388850171]
    q32: [0.38552687388850171, 0.37979173549639705, 0.013238254132370826, -0.70481197558339648, -0.72931852086581173, -0.39923615683249158]
    q41: [0.20516510981568975, 0.085519435358360943, 0, 0, 3.9635382107459927e-16, 0.049377814941068292]
    q42: [0.049377814941068292, 0.22326597142676466, 1.4461942247447539, 1.8, 1.1811581415339609, 0.20516510981568975]
properties:
  dtheta_plus: 1.1816152986709179
  step_length: 0.55000000000000004
  step_height: -0.050000000000000003
  step_duration: 0.76606617318441506
  speed: 0.71795364323911814
  max_abs_torque: 14.879614073984007
  min_normal_force_mg: 0.5362550713209977
  max_friction_ratio: 0.50001303858125068
  swing_clearance_mid: 0.1961799359411579
  cost_of_transport: 0.12055294611615965
  torque_cost: 102.49102316318522
  zero_dynamics_eigenvalue: 0.49633907166004892
  impact_friction_ratio: 0.44307216400449467
  liftoff_velocity: 0.60921651764677642
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 102.491
  max_constraint_violation: 6.99074e-06
  feasible: true
  evaluations: 698
  seconds: 0.169098
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.05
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
  constraint.periodicity: 6.93103e-07
  constraint.eigenvalue: -0.403661
  constraint.phase_velocity: -9.62697
  constraint.torque_q31: -0.993961
  constraint.torque_q32: -0.996264
  constraint.torque_q41: -0.999123
  constraint.torque_q42: -0.99016
  constraint.normal_force: -0.336255
  constraint.friction+: 6.99074e-06
  constraint.friction-: -0.256132
  constraint.torso: -0.9078
  constraint.clearance: 1.12223e-06
  constraint.corner_previous_front: -0.708428
  constraint.corner_current_front: -2.7189
  constraint.clearance_mid: -2.9236
  constraint.swing_descent: -2.49226
  constraint.impact_friction+: -0.862229
  constraint.impact_friction-: -0.0520478
  constraint.liftoff: -0.321379
  constraint.speed_min: -1.39318
