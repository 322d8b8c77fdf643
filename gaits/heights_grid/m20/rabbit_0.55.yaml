format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34312617153646435
  theta_minus: 0.36110314210133981
bezier:
  degree: 5
  coefficients:
    q31: [-0.70436522939480617, -0.77950430720982877, -0.17475573503741856, 0.19742240736613054, -0.091547109587670539, 0.10659693249830066]
    q32: [0.10659693249830066, -0.0089541559773324703, 0.380976206267786, -0.060691607294623452, -1.1031697518687096, -0.70436522939480617]
    q41: [0.23023253462305757, 0.35428169559646588, 3.6368947777139487e-18, 2.146349724606875e-17, 0, 0.016766838112452265]
    q42: [0.016766838112452265, 0.18080474416258166, 0.65857743766640064, 0.71423785368608439, 1.1714607055231059, 0.23023253462305757]
properties:
  dtheta_plus: 0.85881938485096476
  step_length: 0.55000000000000004
  step_duration: 1.2281887014599391
  speed: 0.44781392252364721
  max_abs_torque: 65.795033044044345
  min_normal_force_mg: 0.57980522105589105
  max_friction_ratio: 0.49999997020531839
  swing_clearance_mid: 0.088958087402849162
  cost_of_transport: 0.17240031198945732
  torque_cost: 969.75381645517075
  zero_dynamics_eigenvalue: 0.55676747385610814
  impact_friction_ratio: 0.43315471082092621
  liftoff_velocity: 0.40757398548893231
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 969.751
  max_constraint_violation: 2.10904e-06
  feasible: true
  evaluations: 4749
  seconds: 0.805084
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -2.10904e-06
  constraint.eigenvalue: -0.343233
  constraint.phase_velocity: -1.53587
  constraint.torque_q31: -0.909834
  constraint.torque_q32: -0.807599
  constraint.torque_q41: -0.993382
  constraint.torque_q42: -0.98264
  constraint.normal_force: -0.379803
  constraint.friction+: 3.9705e-07
  constraint.friction-: -0.437173
  constraint.torso: -0.527207
  constraint.clearance: -1.34719e-10
  constraint.clearance_mid: -0.779162
  constraint.swing_descent: -2.11149
  constraint.impact_friction+: -0.856277
  constraint.impact_friction-: -0.0613383
  constraint.liftoff: -0.251737
  constraint.speed_min: -0.492735
