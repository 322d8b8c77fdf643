format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3510271791673093
  theta_minus: 0.26724573653392142
bezier:
  degree: 5
  coefficients:
    q31: [-1.0005900653826094, -2.0803958322544251, -0.4283768342587172, 0.59301395505036081, 0.67079195188650453, -0.05631915969609555]
    q32: [-0.05631915969609555, -1.2980377934114906, -0.089748540324926712, -1.5, -1.5, -1.0005900653826094]
    q41: [0.9938593059899351, 1.1857205372783939, 0, 0, 0, 0.34186332601936897]
    q42: [0.34186332601936897, 0.84035344750319829, 1.8, 1.1896746049795377, 1.8, 0.9938593059899351]
properties:
  dtheta_plus: 0.35654611457761082
  step_length: 0.45000000000000012
  step_height: 0.10000000000000001
  step_duration: 1.5004462759358108
  speed: 0.29991077135990118
  max_abs_torque: 56.017900759182943
  min_normal_force_mg: 0.85454817930895288
  max_friction_ratio: 0.22916370531770525
  swing_clearance_mid: 0.19502124268982168
  cost_of_transport: 0.75866366769228244
  torque_cost: 5857.7583868862112
  zero_dynamics_eigenvalue: 0.49490155343713349
  impact_friction_ratio: 0.34106486888805215
  liftoff_velocity: 0.15055006320627923
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:26Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5858.05
  max_constraint_violation: 2.5722e-06
  feasible: true
  evaluations: 5329
  seconds: 1.43566
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -2.5722e-06
  constraint.eigenvalue: -0.405098
  constraint.phase_velocity: -2.17814
  constraint.torque_q31: -0.860533
  constraint.torque_q32: -0.971441
  constraint.torque_q41: -0.861249
  constraint.torque_q42: -0.994243
  constraint.normal_force: -0.654548
  constraint.friction+: -0.424835
  constraint.friction-: -0.328273
  constraint.torso: 1.55238e-06
  constraint.clearance: -4.22687e-07
  constraint.corner_current_back: -2.86367
  constraint.corner_target_near: -4.27208
  constraint.clearance_mid: -2.90042
  constraint.swing_descent: -29.7486
  constraint.impact_friction+: -0.150427
  constraint.impact_friction-: -0.796039
  constraint.liftoff: -0.280628
  constraint.speed_min: -0.000117456
