format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20539101044755567
  theta_minus: 0.65725202815669193
bezier:
  degree: 5
  coefficients:
    q31: [-0.23231106794805031, -0.009567984236210636, 0.13676785316025319, 0.21335451733743835, 0.45580611982837727, 0.61952522403663057]
    q32: [0.61952522403663057, 0.47723836160826305, -0.072230325519895042, -0.78280254964992668, -0.6431895806402903, -0.23231106794805031]
    q41: [0.13684113507980625, -0.02327868690491583, 0, 0, 0.012193038135447668, 0.15845462831893964]
    q42: [0.15845462831893964, 0.61887107260862861, 1.8, 1.7999999999999998, 1.3179947776303365, 0.13684113507980625]
properties:
  dtheta_plus: 1.2738822988523921
  step_length: 0.64999999999999991
  step_height: -0.14999999999999999
  step_duration: 0.6556322228272029
  speed: 0.9914094783155778
  max_abs_torque: 31.470107006514304
  min_normal_force_mg: 0.19999962650607761
  max_friction_ratio: 0.50004929501841722
  swing_clearance_mid: 0.24224781969684031
  cost_of_transport: 0.17044063590237463
  torque_cost: 108.47339122423662
  zero_dynamics_eigenvalue: 0.3254950769805024
  impact_friction_ratio: 0.31364933494171215
  liftoff_velocity: 0.74787338267863879
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 108.473
  max_constraint_violation: 9.91718e-06
  feasible: true
  evaluations: 562
  seconds: 0.143117
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: 7.39531e-07
  constraint.eigenvalue: -0.574505
  constraint.phase_velocity: -21.2788
  constraint.torque_q31: -0.993372
  constraint.torque_q32: -0.994996
  constraint.torque_q41: -0.99946
  constraint.torque_q42: -0.955984
  constraint.normal_force: 1.64298e-07
  constraint.friction+: 9.91718e-06
  constraint.friction-: -0.20001
  constraint.clearance: 8.36882e-07
  constraint.corner_previous_front: -0.177053
  constraint.corner_current_front: -3.65256
  constraint.clearance_mid: -3.84496
  constraint.swing_descent: -3.61525
  constraint.impact_friction+: -0.776358
  constraint.impact_friction-: -0.17781
  constraint.liftoff: -0.277149
