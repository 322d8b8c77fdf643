format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.45672187637384926
  theta_minus: 0.40179111839107912
bezier:
  degree: 5
  coefficients:
    q31: [-1.2406570244551114, -1.8630845746567379, -0.42710714983769854, 0.44805205277700416, -0.14979349203317749, -0.098614740563510939]
    q32: [-0.098614740563510939, -0.3702410844500087, 0.28639353824066227, -0.74641907410847885, -1.4999999999999991, -1.2406570244551114]
    q41: [0.59744256028673792, 1.3885666087824582, 0, 5.4801972896169164e-18, 4.1038238074702499e-16, 0.030383982033393968]
    q42: [0.030383982033393968, 0.18046969747056249, 1.8, 1.8, 1.2666778405892165, 0.59744256028673792]
properties:
  dtheta_plus: 0.8295145225972117
  step_length: 0.65000000000000013
  step_height: 0.050000000000000003
  step_duration: 1.3980252145886802
  speed: 0.46494154269688176
  max_abs_torque: 87.121403420083112
  min_normal_force_mg: 0.80726867279072789
  max_friction_ratio: 0.49999999095025366
  swing_clearance_mid: 0.22648653635441698
  cost_of_transport: 0.44320472395295218
  torque_cost: 3967.1058150759723
  zero_dynamics_eigenvalue: 0.41059410843470084
  impact_friction_ratio: 0.33094058724593728
  liftoff_velocity: 0.18519504139429005
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3967.09
  max_constraint_violation: 2.89032e-06
  feasible: true
  evaluations: 3468
  seconds: 0.884825
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.05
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
  constraint.periodicity: -2.89032e-06
  constraint.eigenvalue: -0.489406
  constraint.phase_velocity: -1.35458
  constraint.torque_q31: -0.663402
  constraint.torque_q32: -0.953967
  constraint.torque_q41: -0.839266
  constraint.torque_q42: -0.99078
  constraint.normal_force: -0.607268
  constraint.friction+: 1.73089e-07
  constraint.friction-: -0.266938
  constraint.torso: 7.56578e-10
  constraint.clearance: -2.86876e-10
  constraint.corner_current_back: -3.5327
  constraint.corner_target_near: 9.7394e-11
  constraint.clearance_mid: -3.52973
  constraint.swing_descent: -6.84632
  constraint.impact_friction+: -0.788864
  constraint.impact_friction-: -0.160499
  constraint.liftoff: -0.124337
  constraint.speed_min: -0.549843
