format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.0821563166256008
  theta_minus: 0.44542113667869393
bezier:
  degree: 5
  coefficients:
    q31: [0.25740029099423861, 0.3852979888387868, -0.83207718794720342, 0.38311199589003447, 0.55545921872018933, 0.24542120930448591]
    q32: [0.24542120930448591, -0.18083150499356521, 1.5, -0.091124248801500884, 0.088139915332418356, 0.25740029099423861]
    q41: [0.12088678476032123, -0.70409739480243316, 1.7999986659441394, 0.67865020932005471, 0.84402654435130264, 1.1999998547484161]
    q42: [1.1999998547484161, 1.4365901649056865, 1.6261691242203786, 1.8, 0.85996734066699287, 0.12088678476032123]
properties:
  dtheta_plus: 0.36136272783422158
  step_length: 0.35000000000000003
  step_height: -0.20000000000000001
  step_duration: 0.99796976793536529
  speed: 0.35071202680226704
  max_abs_torque: 157.15003335372415
  min_normal_force_mg: 0.79169680437624568
  max_friction_ratio: 0.64908112093969383
  swing_clearance_mid: 0.3581282471757502
  cost_of_transport: 1.5658081246425777
  torque_cost: 26697.658323828444
  zero_dynamics_eigenvalue: 0.45970360868207072
  impact_friction_ratio: 0.030083370898294763
  liftoff_velocity: 0.33690059930981009
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.20.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 24342.9
  max_constraint_violation: 0.0830207
  feasible: false
  evaluations: 1804
  seconds: 0.500967
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.2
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
  constraint.periodicity: 0.0460429
  constraint.eigenvalue: -0.440296
  constraint.phase_velocity: 0.0480529
  constraint.torque_q31: -0.0101297
  constraint.torque_q32: -0.628394
  constraint.torque_q41: -0.381368
  constraint.torque_q42: -0.9549
  constraint.normal_force: -0.637813
  constraint.friction+: 0.0122915
  constraint.friction-: -0.020182
  constraint.torso: -0.177357
  constraint.contact_pull: 0.00640446
  constraint.reach: -0.4
  constraint.clearance: -0.00020373
  constraint.corner_previous_front: -2.36899
  constraint.corner_current_front: 0.0830207
  constraint.clearance_mid: -6.16256
  constraint.swing_descent: -10.6392
  constraint.touchdown_forward: 0.00216471
  constraint.impact_friction+: -0.529844
  constraint.impact_friction-: -0.469704
  constraint.liftoff: -0.34495
  constraint.speed_min: -0.00219211
