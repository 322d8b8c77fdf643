format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38794008435507432
  theta_minus: 0.13092265393269739
bezier:
  degree: 5
  coefficients:
    q31: [-1.214906108864386, -2.2892052119611135, -0.48788616746999763, -1.125095535951973, 0.26144576700295802, -0.38084150890946278]
    q32: [-0.38084150890946278, -1.6214094812157349, 1.4999999999995544, -1.4999999999996323, -1.4999999999999991, -1.214906108864386]
    q41: [1.2000012, 1.754306882829884, 0, 1.7999999999999938, 2.0396496991370585e-16, 0.56959747666569693]
    q42: [0.56959747666569693, 1.5566002074684455, 1.8, 1.7999999999993979, 1.7999999999940086, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999992
  step_height: 0.14999999999999999
  step_duration: 518862.73828777263
  speed: 6.7455219689698024e-07
  max_abs_torque: 70.74339148158856
  min_normal_force_mg: 0.84850136961057343
  max_friction_ratio: 0.32514076229593503
  swing_clearance_mid: 0.28455083544007309
  cost_of_transport: 1.0289602509264868
  torque_cost: 4961390378.6469555
  zero_dynamics_eigenvalue: 0.38595267903263081
  impact_friction_ratio: 0.27961423328675616
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 19638
  max_constraint_violation: 0.676587
  feasible: false
  evaluations: 675
  seconds: 0.208436
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
  settings.step_height: 0.15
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
  constraint.periodicity: -0.676587
  constraint.eigenvalue: -0.514047
  constraint.phase_velocity: -0.907281
  constraint.torque_q31: -0.262571
  constraint.torque_q32: -0.680493
  constraint.torque_q41: -0.48396
  constraint.torque_q42: -0.982944
  constraint.normal_force: -0.438991
  constraint.friction+: 0.0118851
  constraint.friction-: -0.170076
  constraint.torso: 0.00917094
  constraint.contact_pull: -0.0696897
  constraint.reach: 0.00361534
  constraint.clearance: 0.0307375
  constraint.corner_current_back: -3.98889
  constraint.corner_target_near: -1.87047
  constraint.clearance_mid: -4.69102
  constraint.swing_descent: -28.9499
  constraint.touchdown_forward: -14.543
  constraint.impact_friction+: -0.212245
  constraint.impact_friction-: -0.750816
  constraint.liftoff: -0.185378
  constraint.speed_min: 0.0214381
