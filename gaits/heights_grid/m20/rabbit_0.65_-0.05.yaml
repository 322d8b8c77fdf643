format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34047423287186257
  theta_minus: 0.50009875438136397
bezier:
  degree: 5
  coefficients:
    q31: [-0.58223604198309142, -0.67564718031844018, 0.17658176428947067, -0.069454642313938081, 0.07227891860783138, 0.32276025867774705]
    q32: [0.32276025867774705, 0.058644386430402096, 0.97759117365563108, -1.082339386848252, -1.0212056773779716, -0.58223604198309142]
    q41: [0.1487108354685597, 0.18783486467919794, 7.1677028203228125e-17, 6.3325647198484647e-18, 1.5929324678134868e-15, 0.019864208653335838]
    q42: [0.019864208653335838, 0.32570582134239878, 0.13868868398286138, 1.7999999999999992, 1.1583355627094318, 0.1487108354685597]
properties:
  dtheta_plus: 0.86066920591490226
  step_length: 0.64999999999999991
  step_height: -0.050000000000000003
  step_duration: 1.2417691373752433
  speed: 0.52344673453063928
  max_abs_torque: 42.495149655540089
  min_normal_force_mg: 0.59749102069200755
  max_friction_ratio: 0.49999998275952262
  swing_clearance_mid: 0.1145741352753335
  cost_of_transport: 0.15703241938132032
  torque_cost: 660.20777054884798
  zero_dynamics_eigenvalue: 0.41150891664620121
  impact_friction_ratio: 0.42361509004626163
  liftoff_velocity: 0.48594325205476063
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 660.205
  max_constraint_violation: 2.73146e-06
  feasible: true
  evaluations: 1278
  seconds: 0.249811
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -2.73146e-06
  constraint.eigenvalue: -0.488491
  constraint.phase_velocity: -2.01125
  constraint.torque_q31: -0.919974
  constraint.torque_q32: -0.98248
  constraint.torque_q41: -0.997449
  constraint.torque_q42: -0.994059
  constraint.normal_force: -0.39749
  constraint.friction+: -5.15271e-08
  constraint.friction-: -0.447646
  constraint.torso: -0.631229
  constraint.clearance: -5.21377e-09
  constraint.corner_previous_front: -0.697311
  constraint.corner_current_front: -1.52292
  constraint.clearance_mid: -1.29148
  constraint.swing_descent: -2.01608
  constraint.impact_friction+: -0.850455
  constraint.impact_friction-: -0.0703344
  constraint.liftoff: -0.23066
  constraint.speed_min: -0.744844
