format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42599648906284004
  theta_minus: 0.44656810168840982
bezier:
  degree: 5
  coefficients:
    q31: [-1.2312953462605332, -1.9340009205696846, -0.3681300783740134, 0.63206744852683727, 0.14411794273722153, 0.013727753995862402]
    q32: [0.013727753995862402, -0.48473792821559752, -0.13465260290855161, -1.1221655456296875, -1.5, -1.2312953462605332]
    q41: [0.79788292643987768, 1.3518039340430437, 1.096378271102285e-19, 0, 0, 0.052965907429586297]
    q42: [0.052965907429586297, 0.23338402652433246, 1.8, 1.7842377358090509, 1.8, 0.79788292643987768]
properties:
  dtheta_plus: 0.80186050365953776
  step_length: 0.6499999999999998
  step_height: 0.050000000000000003
  step_duration: 1.241443440440374
  speed: 0.52358406257269918
  max_abs_torque: 60.105860133728179
  min_normal_force_mg: 0.54152439894986892
  max_friction_ratio: 0.49999998890576558
  swing_clearance_mid: 0.20346912453124738
  cost_of_transport: 0.34594499026667996
  torque_cost: 2159.0151734074248
  zero_dynamics_eigenvalue: 0.34459014154208617
  impact_friction_ratio: 0.22448666828111394
  liftoff_velocity: 0.19676228355276454
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2159.01
  max_constraint_violation: 3.32115e-06
  feasible: true
  evaluations: 3519
  seconds: 0.881324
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
  constraint.periodicity: -3.32115e-06
  constraint.eigenvalue: -0.55541
  constraint.phase_velocity: -3.37434
  constraint.torque_q31: -0.839603
  constraint.torque_q32: -0.983464
  constraint.torque_q41: -0.907589
  constraint.torque_q42: -0.991384
  constraint.normal_force: -0.341524
  constraint.friction+: 1.32127e-07
  constraint.friction-: -0.261742
  constraint.torso: 5.03779e-09
  constraint.clearance: -2.14457e-09
  constraint.corner_current_back: -3.78471
  constraint.corner_target_near: -0.312397
  constraint.clearance_mid: -3.06938
  constraint.swing_descent: -11.4118
  constraint.impact_friction+: -0.706894
  constraint.impact_friction-: -0.268823
  constraint.liftoff: -0.143759
  constraint.speed_min: -0.74532
