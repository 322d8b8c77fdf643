format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14124168876526991
  theta_minus: 0.68993917268162419
bezier:
  degree: 5
  coefficients:
    q31: [-0.093365366156514959, 0.13331872828522667, 0.012545915723668885, 0.38315143251680528, 0.39991789091029828, 0.50085895016055981]
    q32: [0.50085895016055981, 0.39547991259777893, -0.49826308122720048, -0.50044365308283911, -0.46817637537364815, -0.093365366156514959]
    q41: [0.11120643911368283, -0.073810943997402401, 0, 0.052469330300494971, 0.38783800560305853, 0.58511952937332146]
    q42: [0.58511952937332146, 0.94522265189423493, 1.8, 1.8, 1.3388960606351639, 0.11120643911368283]
properties:
  dtheta_plus: 1.1691945067900014
  step_length: 0.59999999999999998
  step_height: -0.20000000000000001
  step_duration: 0.60286989312996908
  speed: 0.99523961444637876
  max_abs_torque: 43.542669018281678
  min_normal_force_mg: 0.19666677722466355
  max_friction_ratio: 0.36815218403627892
  swing_clearance_mid: 0.24371344999402714
  cost_of_transport: 0.2514998853489756
  torque_cost: 200.29138204614711
  zero_dynamics_eigenvalue: 0.28331756549454146
  impact_friction_ratio: 0.2208013865173887
  liftoff_velocity: 0.75146565819557309
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 200.291
  max_constraint_violation: 4.90499e-06
  feasible: true
  evaluations: 631
  seconds: 0.103555
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.2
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
  constraint.periodicity: -4.90499e-06
  constraint.eigenvalue: -0.616682
  constraint.phase_velocity: -20.2656
  constraint.torque_q31: -0.994928
  constraint.torque_q32: -0.987477
  constraint.torque_q41: -0.985091
  constraint.torque_q42: -0.915735
  constraint.normal_force: 4.45402e-06
  constraint.friction+: -0.0627488
  constraint.friction-: -0.12116
  constraint.torso: -0.827534
  constraint.clearance: 4.94754e-08
  constraint.corner_previous_front: -0.00837244
  constraint.corner_current_front: -3.95256
  constraint.clearance_mid: -3.87427
  constraint.swing_descent: -4.71446
  constraint.impact_friction+: -0.703848
  constraint.impact_friction-: -0.272632
  constraint.liftoff: -0.261521
  constraint.speed_min: -2.31748
