format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22010538671376748
  theta_minus: 0.42101185935789859
bezier:
  degree: 5
  coefficients:
    q31: [-0.25941506407168663, -0.0094676857184648744, 0.064708368138759798, 0.10512874961138023, 0.26992356935816098, 0.38810890618028326]
    q32: [0.38810890618028326, 0.3649751280156544, -0.15358219285312333, -0.82796860952887608, -0.64845565435379082, -0.25941506407168663]
    q41: [0.16868406999417579, -0.028929829054105211, 2.0558654300164344e-17, 3.8273024903007951e-17, 0, 0.1558706216335681]
    q42: [0.1558706216335681, 0.44863592850040623, 1.8, 1.8, 1.169655819571044, 0.16868406999417579]
properties:
  dtheta_plus: 1.1942139483508103
  step_length: 0.49999999999999994
  step_height: -0.050000000000000003
  step_duration: 0.68601607523038333
  speed: 0.72884589451068771
  max_abs_torque: 19.307043739497999
  min_normal_force_mg: 0.57307705949321919
  max_friction_ratio: 0.50001374174804647
  swing_clearance_mid: 0.21762940270965822
  cost_of_transport: 0.13686051662388685
  torque_cost: 76.376625247797548
  zero_dynamics_eigenvalue: 0.51097778147198203
  impact_friction_ratio: 0.35312488184660323
  liftoff_velocity: 0.65045690375274656
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 76.3767
  max_constraint_violation: 7.83064e-06
  feasible: true
  evaluations: 630
  seconds: 0.156324
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: 5.69574e-07
  constraint.eigenvalue: -0.389022
  constraint.phase_velocity: -10.2425
  constraint.torque_q31: -0.99792
  constraint.torque_q32: -0.997297
  constraint.torque_q41: -0.999147
  constraint.torque_q42: -0.983433
  constraint.normal_force: -0.373077
  constraint.friction+: 7.83064e-06
  constraint.friction-: -0.318243
  constraint.torso: -0.916161
  constraint.clearance: 9.7552e-07
  constraint.corner_previous_front: -0.613441
  constraint.corner_current_front: -3.15299
  constraint.clearance_mid: -3.35259
  constraint.swing_descent: -2.73781
  constraint.impact_friction+: -0.804442
  constraint.impact_friction-: -0.138494
  constraint.liftoff: -0.3444
  constraint.speed_min: -1.42948
