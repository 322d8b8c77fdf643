format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12893117733070328
  theta_minus: 0.40576357093104393
bezier:
  degree: 5
  coefficients:
    q31: [-0.10855838210065788, 0.086594792788112163, 0.0068249342156754891, 0.19698200409300867, 0.1609814796317586, 0.13980086569900482]
    q32: [0.13980086569900482, -0.0058509513458338824, -0.60011420774227675, -0.68858900293422742, -0.38494354570085715, -0.10855838210065788]
    q41: [0.11469655904732227, -0.07350353166600436, 1.9224501307622466e-17, 0, 0.37955796621419047, 0.68736755997149124]
    q42: [0.68736755997149124, 1.1290142070581579, 1.8, 1.8, 0.94441521174200871, 0.11469655904732227]
properties:
  dtheta_plus: 0.84985842238824305
  step_length: 0.39999999999999991
  step_height: -0.10000000000000001
  step_duration: 0.60913357062545759
  speed: 0.65667042384362495
  max_abs_torque: 13.355975068522397
  min_normal_force_mg: 0.19136551055564321
  max_friction_ratio: 0.289126911593234
  swing_clearance_mid: 0.22135426847215667
  cost_of_transport: 0.18716019528072
  torque_cost: 106.66297445201529
  zero_dynamics_eigenvalue: 0.36143658920307914
  impact_friction_ratio: 0.20204136297579467
  liftoff_velocity: 0.74745001020394408
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 106.662
  max_constraint_violation: 7.37073e-06
  feasible: true
  evaluations: 714
  seconds: 0.11443
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -7.37073e-06
  constraint.eigenvalue: -0.538563
  constraint.phase_velocity: -8.2648
  constraint.torque_q31: -0.998754
  constraint.torque_q32: -0.994503
  constraint.torque_q41: -0.992072
  constraint.torque_q42: -0.993726
  constraint.normal_force: 3.88815e-06
  constraint.friction+: -0.0568149
  constraint.friction-: -0.139945
  constraint.torso: -0.870465
  constraint.reach: -0.4
  constraint.clearance: -1.11893e-07
  constraint.corner_previous_front: -0.212981
  constraint.corner_current_front: -3.25656
  constraint.clearance_mid: -3.42709
  constraint.swing_descent: -5.72438
  constraint.impact_friction+: -0.688137
  constraint.impact_friction-: -0.292057
  constraint.liftoff: -0.406651
  constraint.speed_min: -1.18892
