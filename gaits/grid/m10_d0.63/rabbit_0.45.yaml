format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27032572908995744
  theta_minus: 0.30270100371563408
bezier:
  degree: 5
  coefficients:
    q31: [-0.4925704218390996, -0.33731942320588026, -0.050286554326339793, -0.012485274636368508, 0.045939636871080936, 0.20002511648283938]
    q32: [0.20002511648283938, 0.23754922902484749, 0.51950757406237202, -0.92439138553141176, -0.88050222705533887, -0.4925704218390996]
    q41: [0.27860302906960688, 0.20919321254790518, 0, 8.1555639997621883e-18, 0, 0.039465418036911983]
    q42: [0.039465418036911983, 0.17131779687384344, 4.1779580369198977e-18, 1.8, 1.1491700180235098, 0.27860302906960688]
properties:
  dtheta_plus: 0.95708904908303338
  step_length: 0.45000000000000001
  step_duration: 0.99824738361108412
  speed: 0.45079006205071048
  max_abs_torque: 26.594638078413155
  min_normal_force_mg: 0.73262426704791928
  max_friction_ratio: 0.45385712968407294
  swing_clearance_mid: 0.077829420850814179
  cost_of_transport: 0.16603781148059402
  torque_cost: 342.76115697161765
  zero_dynamics_eigenvalue: 0.62001020318509659
  impact_friction_ratio: 0.363886086380242
  liftoff_velocity: 0.43596966809288995
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.63 m) (step 0.45 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 342.758
  max_constraint_violation: 5.63917e-06
  feasible: true
  evaluations: 567
  seconds: 0.2273
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -5.63917e-06
  constraint.eigenvalue: -0.27999
  constraint.phase_velocity: -1.88364
  constraint.torque_q31: -0.968565
  constraint.torque_q32: -0.984187
  constraint.torque_q41: -0.990758
  constraint.torque_q42: -0.993477
  constraint.normal_force: -0.53262
  constraint.friction+: -0.107066
  constraint.friction-: -0.504871
  constraint.clearance: -0.0261766
  constraint.clearance_mid: -0.556588
  constraint.swing_descent: -3.50881
  constraint.impact_friction+: -0.905781
  constraint.impact_friction-: -0.221881
  constraint.liftoff: -0.289078
