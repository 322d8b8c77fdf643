format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.084656903733391381
  theta_minus: 0.3461249296697293
bezier:
  degree: 5
  coefficients:
    q31: [-0.012648496047972885, 0.19123803405752005, 0.066577551310585473, 0.20107200132625855, 0.032864777453527796, -0.047378675347255844]
    q32: [-0.047378675347255844, -0.16156337141999966, -0.66145495780676111, -0.44321146387220189, -0.22354286892067038, -0.012648496047972885]
    q41: [0.1523279185280795, -0.11783983835761389, 1.6068942928353124e-17, 0.3209649252373647, 0.77187268981381685, 1.0833519439328865]
    q42: [1.0833519439328865, 1.4162931932961598, 1.8, 1.8, 0.88802162709864729, 0.1523279185280795]
properties:
  dtheta_plus: 0.58815836167340141
  step_length: 0.29999999999999993
  step_height: -0.14999999999999999
  step_duration: 0.63237072265898153
  speed: 0.47440526458683141
  max_abs_torque: 12.565427527408065
  min_normal_force_mg: 0.19948142341165631
  max_friction_ratio: 0.19284251532439492
  swing_clearance_mid: 0.22626458172990152
  cost_of_transport: 0.30238710863777674
  torque_cost: 191.42631014123947
  zero_dynamics_eigenvalue: 0.26148750231054935
  impact_friction_ratio: 0.1531513488882438
  liftoff_velocity: 0.64709338278508677
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.3 m, height -0.15 m, degree 5, started from rabbit_0.30_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 191.426
  max_constraint_violation: 3.96254e-06
  feasible: true
  evaluations: 1981
  seconds: 0.359124
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -8.88246e-08
  constraint.eigenvalue: -0.638512
  constraint.phase_velocity: -3.62458
  constraint.torque_q31: -0.997935
  constraint.torque_q32: -0.995727
  constraint.torque_q41: -0.994525
  constraint.torque_q42: -0.992983
  constraint.normal_force: 3.96254e-06
  constraint.friction+: -0.0994066
  constraint.friction-: -0.127838
  constraint.clearance: -8.56054e-07
  constraint.corner_previous_front: -0.234058
  constraint.corner_current_front: -2.81303
  constraint.clearance_mid: -3.52529
  constraint.swing_descent: -9.78349
  constraint.impact_friction+: -0.744471
  constraint.impact_friction-: -0.441699
  constraint.liftoff: -0.392452
