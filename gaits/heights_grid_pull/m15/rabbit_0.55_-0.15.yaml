format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25847955808602752
  theta_minus: 0.50607717117718187
bezier:
  degree: 5
  coefficients:
    q31: [-0.12776019356479282, -0.27914456407641575, 0.023927321375522542, 0.42697935741950355, 0.1829873281735977, 0.16825973613309983]
    q32: [0.16825973613309983, -0.12149988267532855, -0.68259928356386901, -0.39426413949306521, -0.15900623164791675, -0.12776019356479282]
    q41: [0.005633189924684881, -0.0852747422605349, 0, 0.33393114932206164, 0.77103713513987027, 0.94270678905531824]
    q42: [0.94270678905531824, 1.0608075097993628, 1.779771428877102, 0.58364497798227555, 4.643957394995208e-20, 0.005633189924684881]
properties:
  dtheta_plus: 0.64270233849762393
  step_length: 0.55000000000000004
  step_height: -0.14999999999999999
  step_duration: 1.5214771654163937
  speed: 0.36149080150636209
  max_abs_torque: 78.333355923837786
  min_normal_force_mg: 1.0836439742147439
  max_friction_ratio: 0.49984979788165579
  swing_clearance_mid: 0.07423100419250267
  cost_of_transport: 0.32550804493281876
  torque_cost: 3391.2887028397645
  zero_dynamics_eigenvalue: 0.44700782270353134
  impact_friction_ratio: 0.24142458297150993
  liftoff_velocity: 0.38357541189719191
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3391.29
  max_constraint_violation: 1.50892e-06
  feasible: true
  evaluations: 1870
  seconds: 0.456212
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: 2.55816e-07
  constraint.eigenvalue: -0.452992
  constraint.phase_velocity: -2.97945e-05
  constraint.torque_q31: -0.879464
  constraint.torque_q32: -0.972488
  constraint.torque_q41: -0.727671
  constraint.torque_q42: -0.996482
  constraint.normal_force: -0.883765
  constraint.friction+: -0.000170453
  constraint.friction-: -0.477424
  constraint.torso: -0.641459
  constraint.contact_pull: 6.44222e-07
  constraint.reach: -0.366955
  constraint.clearance: 1.50892e-06
  constraint.corner_previous_front: -1.79823e-07
  constraint.corner_current_front: -1.60611
  constraint.clearance_mid: -0.48462
  constraint.swing_descent: -5.78779
  constraint.touchdown_forward: -0.6149
  constraint.impact_friction+: -0.720718
  constraint.impact_friction-: -0.251354
  constraint.liftoff: -0.226711
  constraint.speed_min: -0.204965
