format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14771427049471825
  theta_minus: 0.44900094866717333
bezier:
  degree: 5
  coefficients:
    q31: [-0.13793527624373231, 0.075958743219604552, 0.026041935076038199, 0.14663315438523872, 0.19987303473240811, 0.22313307469182486]
    q32: [0.22313307469182486, 0.090580040270103857, -0.49867411761044211, -0.79738317355665378, -0.46808348927417087, -0.13793527624373231]
    q41: [0.11474019120197697, -0.072769253890579214, 1.3428941308464326e-17, 5.2564298255473231e-17, 0.30296380757413871, 0.58603392765464579]
    q42: [0.58603392765464579, 1.0322211782194461, 1.8, 1.8, 1.03736239316917, 0.11474019120197697]
properties:
  dtheta_plus: 0.9666335860912475
  step_length: 0.45000000000000001
  step_height: -0.10000000000000001
  step_duration: 0.6143992837515404
  speed: 0.73242272883569548
  max_abs_torque: 19.270188998333396
  min_normal_force_mg: 0.1886512177198241
  max_friction_ratio: 0.33263622202193843
  swing_clearance_mid: 0.22298553421662218
  cost_of_transport: 0.18768188809958936
  torque_cost: 106.35608134005474
  zero_dynamics_eigenvalue: 0.36771074792541586
  impact_friction_ratio: 0.21934083373568267
  liftoff_velocity: 0.76589517526882123
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 106.356
  max_constraint_violation: 6.34708e-06
  feasible: true
  evaluations: 681
  seconds: 0.109671
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -5.91295e-06
  constraint.eigenvalue: -0.532289
  constraint.phase_velocity: -10.5564
  constraint.torque_q31: -0.998313
  constraint.torque_q32: -0.992237
  constraint.torque_q41: -0.993789
  constraint.torque_q42: -0.983496
  constraint.normal_force: 6.34708e-06
  constraint.friction+: -0.0492262
  constraint.friction-: -0.14398
  constraint.torso: -0.888085
  constraint.reach: -0.4
  constraint.clearance: -1.71309e-08
  constraint.corner_previous_front: -0.204619
  constraint.corner_current_front: -3.41147
  constraint.clearance_mid: -3.45971
  constraint.swing_descent: -4.80751
  constraint.impact_friction+: -0.702637
  constraint.impact_friction-: -0.274142
  constraint.liftoff: -0.374411
  constraint.speed_min: -1.44142
