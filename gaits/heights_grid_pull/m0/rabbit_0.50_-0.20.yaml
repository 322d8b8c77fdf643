format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22766694018436148
  theta_minus: 0.50567892759244459
bezier:
  degree: 5
  coefficients:
    q31: [0.043569238009801337, -1.0532405622125041, 1.0555698178162696, 0.43499090365734844, 0.58111257761876123, 0.24342988438512908]
    q32: [0.24342988438512908, -1.1272471784487559, 0.31728222352066088, -0.62751248083972266, 0.12149157469222321, 0.043569238009801337]
    q41: [0.13302955719704307, -0.14052782576929468, 0.087587289879784785, 0.76254073273653411, 0.93464235875552037, 1.2]
    q42: [1.2, 1.4570062137442124, 1.1160708730997155, 1.727546987087716, 0.53115864458526474, 0.13302955719704307]
properties:
  dtheta_plus: 0.34057388581560077
  step_length: 0.5
  step_height: -0.20000000000000001
  step_duration: 1.492822702466587
  speed: 0.3349359566771401
  max_abs_torque: 78.232660554503568
  min_normal_force_mg: 0.80328520063268716
  max_friction_ratio: 0.15608541885596827
  swing_clearance_mid: 0.12644522242932671
  cost_of_transport: 0.51289826429113849
  torque_cost: 4329.4787686936452
  zero_dynamics_eigenvalue: 0.47490102701306625
  impact_friction_ratio: 0.1585329645901864
  liftoff_velocity: 0.29828126394102772
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4329.46
  max_constraint_violation: 7.9594e-06
  feasible: true
  evaluations: 2584
  seconds: 0.63137
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -5.98831e-06
  constraint.eigenvalue: -0.425099
  constraint.phase_velocity: -0.455601
  constraint.torque_q31: -0.853243
  constraint.torque_q32: -0.99198
  constraint.torque_q41: -0.728243
  constraint.torque_q42: -0.99807
  constraint.normal_force: -0.603286
  constraint.friction+: -0.276262
  constraint.friction-: -0.349752
  constraint.torso: -3.83214e-10
  constraint.contact_pull: 7.9594e-06
  constraint.reach: -0.4
  constraint.clearance: 5.40001e-11
  constraint.corner_previous_front: 2.10906e-09
  constraint.corner_current_front: -2.68732
  constraint.clearance_mid: -1.5289
  constraint.swing_descent: -7.39368
  constraint.touchdown_forward: -8.93091e-10
  constraint.impact_friction+: -0.65041
  constraint.impact_friction-: -0.337255
  constraint.liftoff: -0.214899
  constraint.speed_min: -0.116687
