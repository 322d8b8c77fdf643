format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14148974424289157
  theta_minus: 0.31084366513663331
bezier:
  degree: 5
  coefficients:
    q31: [-0.1445328054714124, 0.065382242726868128, 0.12968585621169693, 0.13071673072842913, 0.18176622900697681, 0.14617003567824854]
    q32: [0.14617003567824854, 0.033715376204075775, -0.33699233515376914, -0.76527548901370068, -0.39406262177485324, -0.1445328054714124]
    q41: [0.1610292258259573, -0.048903243593675927, 0, 0, 0.18414841950503838, 0.48429036228568517]
    q42: [0.48429036228568517, 0.88264262119143, 1.8, 1.8, 0.87042967186639586, 0.1610292258259573]
properties:
  dtheta_plus: 0.88918683971633328
  step_length: 0.34999999999999998
  step_height: -0.050000000000000003
  step_duration: 0.58393872716837025
  speed: 0.59937795476798816
  max_abs_torque: 11.175809331733427
  min_normal_force_mg: 0.19999372776872054
  max_friction_ratio: 0.50004658517315459
  swing_clearance_mid: 0.20932817393113809
  cost_of_transport: 0.11549390392955726
  torque_cost: 49.760718720113829
  zero_dynamics_eigenvalue: 0.46594231170126499
  impact_friction_ratio: 0.27214418347200597
  liftoff_velocity: 0.69191718886122078
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 49.7607
  max_constraint_violation: 9.26208e-06
  feasible: true
  evaluations: 901
  seconds: 0.247952
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 5.53699e-07
  constraint.eigenvalue: -0.434058
  constraint.phase_velocity: -7.41517
  constraint.torque_q31: -0.999435
  constraint.torque_q32: -0.994449
  constraint.torque_q41: -0.999276
  constraint.torque_q42: -0.997544
  constraint.normal_force: 6.00433e-06
  constraint.friction+: 9.26208e-06
  constraint.friction-: -0.200003
  constraint.torso: -0.861841
  constraint.clearance: -5.15384e-08
  constraint.corner_previous_front: -0.570703
  constraint.corner_current_front: -2.77026
  constraint.clearance_mid: -3.18656
  constraint.swing_descent: -5.29699
  constraint.impact_friction+: -0.745047
  constraint.impact_friction-: -0.21986
  constraint.liftoff: -0.472522
  constraint.speed_min: -0.997925
