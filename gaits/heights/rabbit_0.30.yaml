format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.170471796287917
  theta_minus: 0.20944421697773866
bezier:
  degree: 5
  coefficients:
    q31: [-0.31757549948913405, -0.10156045282393733, -0.018528018161416717, 0.085490554449822342, 0.10397671150176163, 0.1269876275827061]
    q32: [0.1269876275827061, 0.096363879966618854, -0.36036987340636023, -0.75209924244507975, -0.64038473533081619, -0.31757549948913405]
    q41: [0.29539338546929711, 0.042341238938547965, 5.6782971201560159e-17, 7.4788774077818448e-17, 0, 0.16609915785692811]
    q42: [0.16609915785692811, 0.3800019701336832, 1.691613229094959, 1.8, 1.117958084610827, 0.29539338546929711]
properties:
  dtheta_plus: 0.81526561545175458
  step_length: 0.29999999999999999
  step_duration: 0.71457500211610858
  speed: 0.41982996761934605
  max_abs_torque: 13.657266745734315
  min_normal_force_mg: 0.63586202763225008
  max_friction_ratio: 0.34341707999866311
  swing_clearance_mid: 0.18843145752251045
  cost_of_transport: 0.13838452307992394
  torque_cost: 89.233270954744114
  zero_dynamics_eigenvalue: 0.68025675409731012
  impact_friction_ratio: 0.33741615760012511
  liftoff_velocity: 0.45316967835316824
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 89.2327
  max_constraint_violation: 4.24515e-06
  feasible: true
  evaluations: 615
  seconds: 0.0953828
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -4.24515e-06
  constraint.eigenvalue: -0.219743
  constraint.phase_velocity: -2.7287
  constraint.torque_q31: -0.994418
  constraint.torque_q32: -0.998311
  constraint.torque_q41: -0.997204
  constraint.torque_q42: -0.99171
  constraint.normal_force: -0.435858
  constraint.friction+: -0.175482
  constraint.friction-: -0.342596
  constraint.clearance: -7.25008e-07
  constraint.clearance_mid: -2.76863
  constraint.swing_descent: -5.55269
  constraint.impact_friction+: -0.888217
  constraint.impact_friction-: -0.248802
  constraint.liftoff: -0.435019
