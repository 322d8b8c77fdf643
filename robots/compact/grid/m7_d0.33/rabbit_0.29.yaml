format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.20487913534100571
  theta_minus: 0.23461869057736809
bezier:
  degree: 5
  coefficients:
    q31: [-0.36005963730936968, -0.11899004271006569, 0.026458439746972044, -0.0053855360221754921, 0.070970959481630777, 0.17486710359023613]
    q32: [0.17486710359023613, 0.16622086636367031, -0.063938435888511183, -0.9818288032238659, -0.8488606671102219, -0.36005963730936968]
    q41: [0.24027216000268645, -0.00079333783230114974, 2.3148820857259536e-16, 0.0026295541286959082, 0, 0.065413299411829023]
    q42: [0.065413299411829023, 0.25262950012457841, 1.4828647638072132, 1.8, 1.3300332152602679, 0.24027216000268645]
properties:
  dtheta_plus: 0.98021910148771407
  step_length: 0.28666666666666663
  step_duration: 0.75147319437928117
  speed: 0.3814729105586448
  max_abs_torque: 12.909352134555247
  min_normal_force_mg: 0.84295279155937841
  max_friction_ratio: 0.31260720222464017
  swing_clearance_mid: 0.15137113546367445
  cost_of_transport: 0.13198604790009774
  torque_cost: 77.784911261479877
  zero_dynamics_eigenvalue: 0.6986499639608269
  impact_friction_ratio: 0.24280013134561795
  liftoff_velocity: 0.37869742878162338
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.33 m) (step 0.286667 m, degree 5, started from the neighbouring load's rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 77.7841
  max_constraint_violation: 4.43686e-06
  feasible: true
  evaluations: 539
  seconds: 0.174319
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
  constraint.periodicity: -4.43686e-06
  constraint.eigenvalue: -0.20135
  constraint.phase_velocity: -2.59035
  constraint.torque_q31: -0.996174
  constraint.torque_q32: -0.995898
  constraint.torque_q41: -0.998547
  constraint.torque_q42: -0.992593
  constraint.normal_force: -0.642949
  constraint.friction+: -0.256514
  constraint.friction-: -0.400335
  constraint.clearance: -3.8161e-07
  constraint.clearance_mid: -2.69198
  constraint.swing_descent: -3.84782
  constraint.impact_friction+: -0.819005
  constraint.impact_friction-: -0.347115
  constraint.liftoff: -0.271705
