format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20475028954756022
  theta_minus: 0.23826832892879113
bezier:
  degree: 5
  coefficients:
    q31: [-0.36122159095731027, -0.11602033868870054, -0.0034188029486262933, 0.027893671838633852, 0.049933957089181975, 0.17233576781223114]
    q32: [0.17233576781223114, 0.20537850755093265, -0.12995564364352152, -0.8379131915261766, -0.80580107690212699, -0.36122159095731027]
    q41: [0.25680092432059476, -0.0033353291300396992, 5.2644050542648654e-17, 9.6944051111594725e-17, 7.2515599874960169e-17, 0.075723443734214718]
    q42: [0.075723443734214718, 0.21124705059089458, 1.50770474792125, 1.8, 1.2666914753672427, 0.25680092432059476]
properties:
  dtheta_plus: 0.8714968886727793
  step_length: 0.34999999999999998
  step_duration: 0.87857432464747309
  speed: 0.39837267056539249
  max_abs_torque: 23.215028732160881
  min_normal_force_mg: 1.0478672458749423
  max_friction_ratio: 0.30808747385167745
  swing_clearance_mid: 0.1779079945087263
  cost_of_transport: 0.19160638975736297
  torque_cost: 186.67495021024277
  zero_dynamics_eigenvalue: 0.7090970146533222
  impact_friction_ratio: 0.30269132654458381
  liftoff_velocity: 0.42636070221336997
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 186.674
  max_constraint_violation: 3.0473e-06
  feasible: true
  evaluations: 564
  seconds: 0.0869122
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -3.0473e-06
  constraint.eigenvalue: -0.190903
  constraint.phase_velocity: -1.67011
  constraint.torque_q31: -0.989741
  constraint.torque_q32: -0.993106
  constraint.torque_q41: -0.99763
  constraint.torque_q42: -0.976047
  constraint.normal_force: -0.847862
  constraint.friction+: -0.223231
  constraint.friction-: -0.389122
  constraint.torso: -0.906993
  constraint.reach: -0.4
  constraint.clearance: -3.6194e-07
  constraint.clearance_mid: -2.55816
  constraint.swing_descent: -4.32472
  constraint.impact_friction+: -0.768267
  constraint.impact_friction-: -0.188847
  constraint.liftoff: -0.354776
  constraint.speed_min: -0.327928
