format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42142953751025314
  theta_minus: 0.32552743662544531
bezier:
  degree: 5
  coefficients:
    q31: [-1.2596636121926776, -1.6766010231238548, -0.92151039225749298, 0.35706613105832741, -0.30479189135073648, -0.1138006566962681]
    q32: [-0.1138006566962681, -0.01395470886131589, 1.099442516346343, -1.2942295396198855, -1.5, -1.2596636121926776]
    q41: [0.90239275933156016, 1.2197027492938972, 0, 0, 0.69831200741852983, 0.104580796610138]
    q42: [0.104580796610138, -0.61464653364206756, 1.7897783195995687, 0.56606733972469403, 1.8, 0.90239275933156016]
properties:
  dtheta_plus: 0.77799361630377972
  step_length: 0.55000000000000016
  step_height: 0.10000000000000001
  step_duration: 1.3270990641281277
  speed: 0.41443778755230831
  max_abs_torque: 139.33019847402062
  min_normal_force_mg: 1.0005188305541304
  max_friction_ratio: 0.4299533103907508
  swing_clearance_mid: 0.14847187242415358
  cost_of_transport: 0.61355085673278431
  torque_cost: 8609.8453271737581
  zero_dynamics_eigenvalue: 0.52889112353078427
  impact_friction_ratio: 0.22305685503627326
  liftoff_velocity: 0.088724150525155004
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8609.83
  max_constraint_violation: 7.16688e-06
  feasible: true
  evaluations: 3653
  seconds: 0.620047
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.1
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
  constraint.periodicity: -7.16688e-06
  constraint.eigenvalue: -0.371109
  constraint.phase_velocity: -1.92834
  constraint.torque_q31: -0.685403
  constraint.torque_q32: -0.62879
  constraint.torque_q41: -0.137189
  constraint.torque_q42: -0.924657
  constraint.normal_force: -0.800515
  constraint.friction+: -0.168469
  constraint.friction-: -0.167725
  constraint.torso: 5.85792e-07
  constraint.clearance: -1.48177e-07
  constraint.corner_current_back: -1.8081
  constraint.corner_target_near: -0.376527
  constraint.clearance_mid: -1.96944
  constraint.swing_descent: -11.2531
  constraint.impact_friction+: -0.705714
  constraint.impact_friction-: -0.2703
  constraint.liftoff: -0.0902799
  constraint.speed_min: -0.38158
