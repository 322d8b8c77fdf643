format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10761743938516311
  theta_minus: 0.45467983431308595
bezier:
  degree: 5
  coefficients:
    q31: [-0.044057324800431619, 0.17082628911526346, 0.10400033151217163, 0.27203564612643816, 0.16088322849990014, 0.1322315839354215]
    q32: [0.1322315839354215, 0.047985871378428246, -0.51485252295085948, -0.45928805967420383, -0.28091427067513236, -0.044057324800431619]
    q41: [0.15426250469463576, -0.07696561312694461, 0, 0.23638733492063577, 0.64618548343142934, 0.92627923461942763]
    q42: [0.92627923461942763, 1.2400367325727049, 1.8, 1.8, 0.977463705719957, 0.15426250469463576]
properties:
  dtheta_plus: 0.8250247699663682
  step_length: 0.40000000000000008
  step_height: -0.14999999999999999
  step_duration: 0.61214111205345478
  speed: 0.65344410320388735
  max_abs_torque: 16.22063160235837
  min_normal_force_mg: 0.19804020772960154
  max_friction_ratio: 0.26752633939550002
  swing_clearance_mid: 0.22948813061307927
  cost_of_transport: 0.22765692059495121
  torque_cost: 151.58362796890589
  zero_dynamics_eigenvalue: 0.28007748165539237
  impact_friction_ratio: 0.20399486562281796
  liftoff_velocity: 0.6901152943358887
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 151.583
  max_constraint_violation: 9.32865e-06
  feasible: true
  evaluations: 664
  seconds: 0.160115
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.15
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
  constraint.periodicity: -9.32865e-06
  constraint.eigenvalue: -0.619923
  constraint.phase_velocity: -8.43783
  constraint.torque_q31: -0.997572
  constraint.torque_q32: -0.992406
  constraint.torque_q41: -0.992458
  constraint.torque_q42: -0.988306
  constraint.normal_force: 2.91098e-06
  constraint.friction+: -0.0600441
  constraint.friction-: -0.117396
  constraint.torso: -0.76448
  constraint.clearance: -2.04849e-07
  constraint.corner_previous_front: -0.139419
  constraint.corner_current_front: -3.26488
  constraint.clearance_mid: -3.58976
  constraint.swing_descent: -7.06191
  constraint.impact_friction+: -0.689789
  constraint.impact_friction-: -0.290032
  constraint.liftoff: -0.331717
  constraint.speed_min: -1.17816
