format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37240199970204246
  theta_minus: 0.40106630181186376
bezier:
  degree: 5
  coefficients:
    q31: [-0.92411771212531402, -1.0666034682131591, -0.29375264871457424, 0.093314838694607438, -0.19241429720066208, -0.0069765097436609858]
    q32: [-0.0069765097436609858, -0.16583552798407702, 0.56391946081849054, -0.72164602420195401, -1.3446692765152644, -0.92411771212531402]
    q41: [0.30554851544255984, 0.50137401279438687, 2.0662733473558216e-16, 0, 7.573050530857578e-16, 0.018202713707066328]
    q42: [0.018202713707066328, 0.19706795964519652, 0, 1.8, 1.3440760326085195, 0.30554851544255984]
properties:
  dtheta_plus: 0.94346904949474297
  step_length: 0.60000000000000009
  step_duration: 1.1368198651537953
  speed: 0.52778810292766021
  max_abs_torque: 48.76481895208002
  min_normal_force_mg: 0.56291221615204945
  max_friction_ratio: 0.59999996318724158
  swing_clearance_mid: 0.10915789600419012
  cost_of_transport: 0.19411383685132316
  torque_cost: 896.45150230943955
  zero_dynamics_eigenvalue: 0.47009474486423891
  impact_friction_ratio: 0.44778495129179224
  liftoff_velocity: 0.45467992712310756
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.21 m) (step 0.6 m, degree 5, started from the neighbouring load's rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 896.449
  max_constraint_violation: 2.26782e-06
  feasible: true
  evaluations: 514
  seconds: 0.222237
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -2.26782e-06
  constraint.eigenvalue: -0.429905
  constraint.phase_velocity: -2.9058
  constraint.torque_q31: -0.909895
  constraint.torque_q32: -0.89431
  constraint.torque_q41: -0.989521
  constraint.torque_q42: -0.995922
  constraint.normal_force: -0.362911
  constraint.friction+: 2.89686e-07
  constraint.friction-: -0.484561
  constraint.clearance: -0.124145
  constraint.clearance_mid: -1.18316
  constraint.swing_descent: -3.35669
  constraint.impact_friction+: -0.956289
  constraint.impact_friction-: -0.138923
  constraint.liftoff: -0.257773
