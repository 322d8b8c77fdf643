format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.39189154826974315
  theta_minus: 0.1279700942573351
bezier:
  degree: 5
  coefficients:
    q31: [-1.1928276382250065, -2.4655916785209255, -0.10264093605008311, -1.3974223062550053, 0.37979811073165642, -0.36346966184285123]
    q32: [-0.36346966184285123, -1.8139811802003687, 1.4999999049364263, -1.5, -1.4999999998858877, -1.1928276382250065]
    q41: [1.2000012, 1.7590717002544352, 3.3725931923158003e-10, 1.8, 0, 0.58100853228984572]
    q42: [0.58100853228984572, 1.5960957124079445, 1.8, 1.7999999773673916, 1.7999999999985989, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999998
  step_height: 0.14999999999999999
  step_duration: 519861.64252707944
  speed: 6.7325605770533177e-07
  max_abs_torque: 66.283191911475541
  min_normal_force_mg: 0.76869571134661985
  max_friction_ratio: 0.30697199106450668
  swing_clearance_mid: 0.26918890255974209
  cost_of_transport: 0.993057486988981
  torque_cost: 4596273825.739646
  zero_dynamics_eigenvalue: 0.40415044154568047
  impact_friction_ratio: 0.32528237259107451
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 19845.7
  max_constraint_violation: 0.674945
  feasible: false
  evaluations: 2258
  seconds: 0.600189
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.15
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
  constraint.periodicity: -0.674945
  constraint.eigenvalue: -0.49585
  constraint.phase_velocity: -1.0175
  constraint.torque_q31: -0.0130011
  constraint.torque_q32: -0.525438
  constraint.torque_q41: -0.568347
  constraint.torque_q42: -0.962351
  constraint.normal_force: -0.204342
  constraint.friction+: 0.265555
  constraint.friction-: -0.193091
  constraint.torso: 0.000113897
  constraint.clearance: 0.0284544
  constraint.corner_current_back: -3.98939
  constraint.corner_target_near: -2.00758
  constraint.clearance_mid: -4.38378
  constraint.swing_descent: -32.0513
  constraint.impact_friction+: -0.166149
  constraint.impact_friction-: -0.784806
  constraint.liftoff: -0.205111
  constraint.speed_min: 0.00396857
