format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27231084283079149
  theta_minus: 0.30032848534224255
bezier:
  degree: 5
  coefficients:
    q31: [-0.46599623872971324, -0.30506674297341857, 0.02290490944107481, -0.056277251067327283, 0.050531311372910538, 0.21893886044384281]
    q32: [0.21893886044384281, 0.25714177677568922, 0.68818471030408623, -1.0367715214100961, -0.89294188424359466, -0.46599623872971324]
    q41: [0.2587977052593452, 0.19257690208670586, 1.4018110367221572e-16, 3.5200464710413217e-17, 2.1262850352057163e-17, 0.034206163258301107]
    q42: [0.034206163258301107, 0.18284658408444746, 2.3753501654448172e-17, 1.8, 1.1558141229863665, 0.2587977052593452]
properties:
  dtheta_plus: 0.92364889538482464
  step_length: 0.45000000000000007
  step_duration: 1.1317980343105714
  speed: 0.39759743908206657
  max_abs_torque: 32.895881208960262
  min_normal_force_mg: 0.8158427940193228
  max_friction_ratio: 0.44464641661541049
  swing_clearance_mid: 0.078897580348037177
  cost_of_transport: 0.20886612210089595
  torque_cost: 548.91285368882552
  zero_dynamics_eigenvalue: 0.61787607059309724
  impact_friction_ratio: 0.33178405790272503
  liftoff_velocity: 0.42083455075794335
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.63 m) (step 0.45 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:57:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 548.904
  max_constraint_violation: 9.62405e-06
  feasible: true
  evaluations: 551
  seconds: 0.252865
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
  constraint.periodicity: -9.62405e-06
  constraint.eigenvalue: -0.282124
  constraint.phase_velocity: -0.707393
  constraint.torque_q31: -0.952282
  constraint.torque_q32: -0.969777
  constraint.torque_q41: -0.989556
  constraint.torque_q42: -0.989275
  constraint.normal_force: -0.615833
  constraint.friction+: -0.126739
  constraint.friction-: -0.677635
  constraint.clearance: -0.0325312
  constraint.clearance_mid: -0.577952
  constraint.swing_descent: -3.5554
  constraint.impact_friction+: -0.884378
  constraint.impact_friction-: -0.25457
  constraint.liftoff: -0.259598
