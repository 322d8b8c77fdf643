format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30693494138296007
  theta_minus: 0.33139408335337894
bezier:
  degree: 5
  coefficients:
    q31: [-0.62716971931335508, -0.53080519156025829, -0.099197144705045245, 0.094863218189225856, -0.07581690348016952, 0.12429203094277133]
    q32: [0.12429203094277133, 0.10237143698626427, 0.59451732495391096, -0.78153107672310851, -1.112902008234582, -0.62716971931335508]
    q41: [0.25563681157795937, 0.20692311670567876, 2.9471520870993702e-16, 3.7819099648708181e-20, 1.1375551345152429e-16, 0.029371360538384558]
    q42: [0.029371360538384558, 0.17474590486354596, 1.7374561467098254e-21, 1.8, 1.2843774646738761, 0.25563681157795937]
properties:
  dtheta_plus: 0.93053956075503663
  step_length: 0.5
  step_duration: 1.1278529296372972
  speed: 0.44332021211382006
  max_abs_torque: 39.315591332129827
  min_normal_force_mg: 0.76174845960456428
  max_friction_ratio: 0.54520686976194166
  swing_clearance_mid: 0.089744389609289876
  cost_of_transport: 0.19529373689488722
  torque_cost: 585.08591497860527
  zero_dynamics_eigenvalue: 0.57875480797127166
  impact_friction_ratio: 0.36700698589262232
  liftoff_velocity: 0.44811914042992679
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.21 m) (step 0.5 m, degree 5, started from the neighbouring load's rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 585.082
  max_constraint_violation: 3.56418e-06
  feasible: true
  evaluations: 497
  seconds: 0.244313
  nlopt_status: 3
  settings.step_length: 0.5
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.56418e-06
  constraint.eigenvalue: -0.321245
  constraint.phase_velocity: -1.46565
  constraint.torque_q31: -0.932797
  constraint.torque_q32: -0.931301
  constraint.torque_q41: -0.980327
  constraint.torque_q42: -0.986768
  constraint.normal_force: -0.561745
  constraint.friction+: -0.0417371
  constraint.friction-: -0.596213
  constraint.clearance: -0.0686986
  constraint.clearance_mid: -0.794888
  constraint.swing_descent: -3.3581
  constraint.impact_friction+: -0.9078
  constraint.impact_friction-: -0.218728
  constraint.liftoff: -0.284791
