format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.20527617286117963
  theta_minus: 0.2341492644221084
bezier:
  degree: 5
  coefficients:
    q31: [-0.3621436092569541, -0.11470898898027521, 0.025714993881065247, -0.0024398421606577031, 0.065802970085114057, 0.17274729389445162]
    q32: [0.17274729389445162, 0.17329699125196035, -0.091973014266041861, -0.96813621843886088, -0.87111095743602329, -0.3621436092569541]
    q41: [0.23578454527791265, -0.015882120500920971, 8.1984712016649656e-17, 0.0091665814508195363, 0, 0.060853747837715119]
    q42: [0.060853747837715119, 0.23217153017369752, 1.5680623935253555, 1.8, 1.380223107634736, 0.23578454527791265]
properties:
  dtheta_plus: 0.98049345767665297
  step_length: 0.28666666666666668
  step_duration: 0.74850313179738626
  speed: 0.38298659616599312
  max_abs_torque: 13.358258711921119
  min_normal_force_mg: 0.85399096445157685
  max_friction_ratio: 0.30461385501218557
  swing_clearance_mid: 0.15877581333551583
  cost_of_transport: 0.13412820029108194
  torque_cost: 76.491407366838715
  zero_dynamics_eigenvalue: 0.70480622512690572
  impact_friction_ratio: 0.2412543419430509
  liftoff_velocity: 0.37806783609996419
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.17 m) (step 0.286667 m, degree 5, started from the neighbouring load's rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 76.4906
  max_constraint_violation: 4.00805e-06
  feasible: true
  evaluations: 640
  seconds: 0.209476
  nlopt_status: 3
  settings.step_length: 0.286667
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
  constraint.periodicity: -4.00805e-06
  constraint.eigenvalue: -0.195194
  constraint.phase_velocity: -2.70802
  constraint.torque_q31: -0.995943
  constraint.torque_q32: -0.996371
  constraint.torque_q41: -0.99866
  constraint.torque_q42: -0.992069
  constraint.normal_force: -0.653987
  constraint.friction+: -0.288134
  constraint.friction-: -0.404105
  constraint.clearance: -3.10907e-07
  constraint.clearance_mid: -2.87258
  constraint.swing_descent: -3.81336
  constraint.impact_friction+: -0.817792
  constraint.impact_friction-: -0.34874
  constraint.liftoff: -0.27981
