format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.31160533103033333
  theta_minus: 0.32411777908870715
bezier:
  degree: 5
  coefficients:
    q31: [-0.55100728477121763, -0.50709042392167436, -0.03072264344185964, -0.064149758840770024, -0.0027193935643079724, 0.16974317183858773]
    q32: [0.16974317183858773, 0.11192724354030605, 0.86197008179364021, -0.85031463275913999, -0.95734663513901386, -0.55100728477121763]
    q41: [0.18431913993721386, 0.3157396011774744, 1.9952044935092723e-17, 0, 0, 0.028478784022453855]
    q42: [0.028478784022453855, 0.30623763298203599, 4.7929594986052621e-17, 1.2736399867914299, 0.96186842647166371, 0.18431913993721386]
properties:
  dtheta_plus: 1.0270887036902021
  step_length: 0.41166666666666663
  step_duration: 1.0302425505964963
  speed: 0.3995822793654924
  max_abs_torque: 23.832609946922528
  min_normal_force_mg: 0.54838792713081852
  max_friction_ratio: 0.55879659752083433
  swing_clearance_mid: 0.054882000343239423
  cost_of_transport: 0.10800337667128335
  torque_cost: 306.63142509543798
  zero_dynamics_eigenvalue: 0.58738226211017186
  impact_friction_ratio: 0.3231472747834041
  liftoff_velocity: 0.36501261687858377
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.5 m) (step 0.411667 m, degree 5, started from the neighbouring load's rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 306.628
  max_constraint_violation: 5.57396e-06
  feasible: true
  evaluations: 464
  seconds: 0.145267
  nlopt_status: 3
  settings.step_length: 0.411667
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
  constraint.periodicity: -5.57396e-06
  constraint.eigenvalue: -0.312618
  constraint.phase_velocity: -1.63437
  constraint.torque_q31: -0.974756
  constraint.torque_q32: -0.9794
  constraint.torque_q41: -0.990341
  constraint.torque_q42: -0.998919
  constraint.normal_force: -0.348384
  constraint.friction+: -0.0225934
  constraint.friction-: -0.467193
  constraint.clearance: 9.23537e-07
  constraint.clearance_mid: -0.338585
  constraint.swing_descent: -2.18765
  constraint.impact_friction+: -0.878422
  constraint.impact_friction-: -0.263439
  constraint.liftoff: -0.205254
