format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.35132787064362492
  theta_minus: 0.35328847756861442
bezier:
  degree: 5
  coefficients:
    q31: [-0.71141657860657836, -0.62946299535650241, -0.16363660182561632, -0.22360324815406984, -0.39146360076074987, 0.0013048497952126981]
    q32: [0.0013048497952126981, 0.29585511173811307, 0.73520550681124985, -1.2194887570956365, -1.1475752822357057, -0.71141657860657836]
    q41: [0.2026242491628685, 0.36569099388293241, 2.7293095626428066e-17, 0, 0.47989251501307961, 0.18777670386370401]
    q42: [0.18777670386370401, -0.097905703448610076, 1.897247922731226e-16, 1.5270255547262443, 0.93878655761726026, 0.2026242491628685]
properties:
  dtheta_plus: 1.4298816476019829
  step_length: 0.45333333333333337
  step_duration: 0.83777474662011908
  speed: 0.54111601616334348
  max_abs_torque: 35.071656198608984
  min_normal_force_mg: 0.69103230863577858
  max_friction_ratio: 0.40414707760594398
  swing_clearance_mid: 0.050361870245107465
  cost_of_transport: 0.13824468233711668
  torque_cost: 334.19737824729725
  zero_dynamics_eigenvalue: 0.60819233672089046
  impact_friction_ratio: 0.36175149505253418
  liftoff_velocity: 0.43869041899314148
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.33 m) (step 0.453333 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 334.195
  max_constraint_violation: 4.46366e-06
  feasible: true
  evaluations: 769
  seconds: 0.248464
  nlopt_status: 3
  settings.step_length: 0.453333
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.041
  settings.clearance_floor: 0.049
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -4.46366e-06
  constraint.eigenvalue: -0.291808
  constraint.phase_velocity: -5.07955
  constraint.torque_q31: -0.945332
  constraint.torque_q32: -0.988936
  constraint.torque_q41: -0.994535
  constraint.torque_q42: -0.997721
  constraint.normal_force: -0.491031
  constraint.friction+: -0.13534
  constraint.friction-: -0.314925
  constraint.clearance: 7.96321e-07
  constraint.clearance_mid: -0.228338
  constraint.swing_descent: -1.8881
  constraint.impact_friction+: -0.904394
  constraint.impact_friction-: -0.22404
  constraint.liftoff: -0.19782
