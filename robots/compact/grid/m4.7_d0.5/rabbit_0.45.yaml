format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.35294047432592945
  theta_minus: 0.35185960862687415
bezier:
  degree: 5
  coefficients:
    q31: [-0.65117336859283448, -0.55669630132224701, -0.10672291089737021, -0.2074493258444442, -0.36369474361899701, 0.049273054307086922]
    q32: [0.049273054307086922, 0.37932387334199569, 0.82815250378226879, -1.2626924236180586, -1.0978108784402065, -0.65117336859283448]
    q41: [0.19638367075166951, 0.35395614744723142, 1.004848961952947e-16, 3.9796319976248441e-16, 0.52615626569698482, 0.20435872053816506]
    q42: [0.20435872053816506, -0.12961753650655522, 5.7846342034428878e-21, 1.5693834090432859, 0.92296577560092341, 0.19638367075166951]
properties:
  dtheta_plus: 1.4762490423504939
  step_length: 0.45333333333333325
  step_duration: 0.8420109923400878
  speed: 0.53839360466476205
  max_abs_torque: 36.385282003976265
  min_normal_force_mg: 0.75064119663647233
  max_friction_ratio: 0.37268525699050403
  swing_clearance_mid: 0.050271236016109611
  cost_of_transport: 0.15430170939128804
  torque_cost: 388.34071211090645
  zero_dynamics_eigenvalue: 0.63032435412823318
  impact_friction_ratio: 0.35940769629176622
  liftoff_velocity: 0.43228722435716715
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.5 m) (step 0.453333 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 388.338
  max_constraint_violation: 5.06688e-06
  feasible: true
  evaluations: 548
  seconds: 0.183329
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
  constraint.periodicity: -5.06688e-06
  constraint.eigenvalue: -0.269676
  constraint.phase_velocity: -4.81115
  constraint.torque_q31: -0.94116
  constraint.torque_q32: -0.986418
  constraint.torque_q41: -0.992013
  constraint.torque_q42: -0.996836
  constraint.normal_force: -0.550639
  constraint.friction+: -0.170631
  constraint.friction-: -0.338617
  constraint.clearance: 7.05467e-07
  constraint.clearance_mid: -0.226128
  constraint.swing_descent: -1.86963
  constraint.impact_friction+: -0.902865
  constraint.impact_friction-: -0.226413
  constraint.liftoff: -0.186617
