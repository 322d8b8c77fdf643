format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10051755754513908
  theta_minus: 0.30683165726382883
bezier:
  degree: 5
  coefficients:
    q31: [-0.055060631046330702, 0.12278987715634003, 0.074532643768752571, 0.23890321985816038, 0.071900283063326437, -0.0062060357134091776]
    q32: [-0.0062060357134091776, -0.14213979550541606, -0.59240012358175542, -0.52176947928245498, -0.25233475065968453, -0.055060631046330702]
    q41: [0.1375156611847812, -0.066254813741771362, 4.8820861497369736e-19, 0.053849567414269002, 0.53286456369090163, 0.85450490013687397]
    q42: [0.85450490013687397, 1.2388623106920491, 1.8, 1.7098092811058756, 0.77872123092128998, 0.1375156611847812]
properties:
  dtheta_plus: 0.65859612373208642
  step_length: 0.29999999999999993
  step_height: -0.10000000000000001
  step_duration: 0.59409190782459909
  speed: 0.50497237220166369
  max_abs_torque: 18.594217700371132
  min_normal_force_mg: 0.19883788130747254
  max_friction_ratio: 0.26120670610107333
  swing_clearance_mid: 0.20895409991692496
  cost_of_transport: 0.18899495632720884
  torque_cost: 95.912319417061696
  zero_dynamics_eigenvalue: 0.34295354186177079
  impact_friction_ratio: 0.18180687567944562
  liftoff_velocity: 0.69850957321080143
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.3 m, height -0.1 m, degree 5, started from rabbit_0.30_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 95.9119
  max_constraint_violation: 3.96908e-06
  feasible: true
  evaluations: 1046
  seconds: 0.256394
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.1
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
  constraint.periodicity: -3.96908e-06
  constraint.eigenvalue: -0.557046
  constraint.phase_velocity: -4.84915
  constraint.torque_q31: -0.999054
  constraint.torque_q32: -0.996601
  constraint.torque_q41: -0.984634
  constraint.torque_q42: -0.996891
  constraint.normal_force: 1.18486e-06
  constraint.friction+: -0.0635817
  constraint.friction-: -0.136084
  constraint.torso: -0.809642
  constraint.clearance: -2.11018e-09
  constraint.corner_previous_front: -0.327819
  constraint.corner_current_front: -2.53268
  constraint.clearance_mid: -3.17908
  constraint.swing_descent: -8.36458
  constraint.impact_friction+: -0.670811
  constraint.impact_friction-: -0.313061
  constraint.liftoff: -0.484102
  constraint.speed_min: -0.683247
