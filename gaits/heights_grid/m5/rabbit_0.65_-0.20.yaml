format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15238760753861441
  theta_minus: 0.73176095521112616
bezier:
  degree: 5
  coefficients:
    q31: [-0.10675251872352211, 0.12311949194501766, 0.24575326119128679, 0.42308270677030663, 0.56307180212653529, 0.70011104262695034]
    q32: [0.70011104262695034, 0.61581855816396558, 0.024147852280436526, -0.51381584336878727, -0.44574159283371817, -0.10675251872352211]
    q41: [0.13765760824780346, -0.0025225585429388409, 1.8734822958136384e-16, 0, 0.15678051468231932, 0.29222761104633976]
    q42: [0.29222761104633976, 0.65343490606207411, 1.8, 1.7999999999999996, 1.3213869641040559, 0.13765760824780346]
properties:
  dtheta_plus: 1.3813306938049521
  step_length: 0.65000000000000013
  step_height: -0.20000000000000001
  step_duration: 0.57730984498834781
  speed: 1.1259118576318743
  max_abs_torque: 38.915681193562996
  min_normal_force_mg: 0.19761720500490482
  max_friction_ratio: 0.44512496362023829
  swing_clearance_mid: 0.25590954877387606
  cost_of_transport: 0.18430099290015181
  torque_cost: 123.99655674975025
  zero_dynamics_eigenvalue: 0.30450200995984172
  impact_friction_ratio: 0.28354401175148064
  liftoff_velocity: 0.78768874724573079
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 123.997
  max_constraint_violation: 7.06184e-07
  feasible: true
  evaluations: 560
  seconds: 0.13342
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: 7.06184e-07
  constraint.eigenvalue: -0.595498
  constraint.phase_velocity: -30.8343
  constraint.torque_q31: -0.996619
  constraint.torque_q32: -0.996651
  constraint.torque_q41: -0.998042
  constraint.torque_q42: -0.932692
  constraint.normal_force: 4.18981e-07
  constraint.friction+: -0.0121226
  constraint.friction-: -0.150617
  constraint.torso: -0.809227
  constraint.clearance: 5.11633e-07
  constraint.corner_previous_front: -0.081227
  constraint.corner_current_front: -3.76059
  constraint.clearance_mid: -4.11819
  constraint.swing_descent: -4.51669
  constraint.impact_friction+: -0.753827
  constraint.impact_friction-: -0.208247
  constraint.liftoff: -0.269149
  constraint.speed_min: -2.75304
