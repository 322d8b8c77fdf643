format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33911087602419471
  theta_minus: 0.24545098230213799
bezier:
  degree: 5
  coefficients:
    q31: [-0.95022295830049353, -1.0625370375519845, -0.36769932842920394, 0.32018113529158071, -0.19062177527422211, -0.13213660980506842]
    q32: [-0.13213660980506842, -0.32889659007161542, 0.034343963348051343, -0.75875189148946365, -1.4999999999999991, -0.95022295830049353]
    q41: [0.55854986743403112, 0.62311699018167976, 1.9450766968891241e-16, 0, 0, 0.091500887095846181]
    q42: [0.091500887095846181, 0.29648174694438706, 1.7999999999999967, 1.7999999999999994, 1.7999999999999998, 0.55854986743403112]
properties:
  dtheta_plus: 0.69394446481572303
  step_length: 0.45000000000000018
  step_height: 0.050000000000000003
  step_duration: 1.3307927423932087
  speed: 0.33814431478695195
  max_abs_torque: 64.985048242218497
  min_normal_force_mg: 1.0883520725047167
  max_friction_ratio: 0.34879138360868817
  swing_clearance_mid: 0.23689494867818001
  cost_of_transport: 0.37882164603876789
  torque_cost: 2725.7151787051885
  zero_dynamics_eigenvalue: 0.5797436639454413
  impact_friction_ratio: 0.26891795777086436
  liftoff_velocity: 0.27760182646531345
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2725.71
  max_constraint_violation: 2.46103e-06
  feasible: true
  evaluations: 1311
  seconds: 0.208489
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.05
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
  constraint.periodicity: -2.46103e-06
  constraint.eigenvalue: -0.320256
  constraint.phase_velocity: -0.272343
  constraint.torque_q31: -0.814137
  constraint.torque_q32: -0.924524
  constraint.torque_q41: -0.879409
  constraint.torque_q42: -0.978306
  constraint.normal_force: -0.888351
  constraint.friction+: -0.164568
  constraint.friction-: -0.461844
  constraint.torso: -0.354489
  constraint.reach: -0.4
  constraint.clearance: -1.7278e-10
  constraint.corner_current_back: -4.34262
  constraint.corner_target_near: -9.90083e-11
  constraint.clearance_mid: -3.7379
  constraint.swing_descent: -10.8475
  constraint.impact_friction+: -0.742538
  constraint.impact_friction-: -0.223154
  constraint.liftoff: -0.252149
  constraint.speed_min: -0.127177
