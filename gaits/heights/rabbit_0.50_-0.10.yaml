format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16704229958947039
  theta_minus: 0.49138912237282095
bezier:
  degree: 5
  coefficients:
    q31: [-0.17651254985547912, 0.048415888639564336, 0.17507844073838166, 0.21728758230696102, 0.28770064032657899, 0.32786741115993767]
    q32: [0.32786741115993767, 0.23604381587555723, -0.15545659016881824, -0.73155918024752165, -0.46498466880541178, -0.17651254985547912]
    q41: [0.15542228360799321, -0.017344042426461787, 8.9404327582691401e-19, 4.0130515216777428e-17, 0.21629458487440073, 0.46352520550174231]
    q42: [0.46352520550174231, 0.85364032005243384, 1.8, 1.8, 1.0251532006418496, 0.15542228360799321]
properties:
  dtheta_plus: 1.1415682573215302
  step_length: 0.5
  step_height: -0.10000000000000001
  step_duration: 0.60375131722986475
  speed: 0.82815554307045303
  max_abs_torque: 16.460457651450614
  min_normal_force_mg: 0.1999936021929849
  max_friction_ratio: 0.58451594552443442
  swing_clearance_mid: 0.22751905437417874
  cost_of_transport: 0.12954899798923006
  torque_cost: 68.612635063717335
  zero_dynamics_eigenvalue: 0.36655205200180896
  impact_friction_ratio: 0.30460630955007295
  liftoff_velocity: 0.77813491208294139
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 68.6124
  max_constraint_violation: 8.54368e-06
  feasible: true
  evaluations: 589
  seconds: 0.0916483
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -8.17691e-06
  constraint.eigenvalue: -0.533448
  constraint.phase_velocity: -15.2981
  constraint.torque_q31: -0.998022
  constraint.torque_q32: -0.993581
  constraint.torque_q41: -0.999214
  constraint.torque_q42: -0.987958
  constraint.normal_force: 8.54368e-06
  constraint.friction+: -0.0030966
  constraint.friction-: -0.218778
  constraint.clearance: -5.189e-07
  constraint.corner_previous_front: -0.290002
  constraint.corner_current_front: -3.25447
  constraint.clearance_mid: -3.55038
  constraint.swing_descent: -4.41966
  constraint.impact_friction+: -0.865351
  constraint.impact_friction-: -0.282575
  constraint.liftoff: -0.359509
