format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.23917619146626665
  theta_minus: 0.26537275889622713
bezier:
  degree: 5
  coefficients:
    q31: [-0.45934541830400788, -0.26582061329738227, -0.047918359553705284, -0.014814548933470043, 0.033113666568379704, 0.15213360187210326]
    q32: [0.15213360187210326, 0.15046408560763563, 0.34099571590007777, -0.96795415264220497, -0.91116779290681882, -0.45934541830400788]
    q41: [0.23664975071885178, 0.079319083430152759, 4.7096793445241318e-20, 0.0048575096140284048, 1.2649193299820951e-17, 0.040702607505282026]
    q42: [0.040702607505282026, 0.20768132670766182, 0.3227187221882824, 1.8, 1.2619523239686801, 0.23664975071885178]
properties:
  dtheta_plus: 1.0398940147452396
  step_length: 0.32833333333333325
  step_duration: 0.77963986481784386
  speed: 0.4211346137489333
  max_abs_torque: 12.776650184934425
  min_normal_force_mg: 0.77621781854574989
  max_friction_ratio: 0.36191314749472109
  swing_clearance_mid: 0.081857331331087968
  cost_of_transport: 0.10534135156518723
  torque_cost: 87.465182202442804
  zero_dynamics_eigenvalue: 0.65993695816330267
  impact_friction_ratio: 0.27880833712837483
  liftoff_velocity: 0.3808930871741662
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0 m) (step 0.328333 m, degree 5, started from the neighbouring load's rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 87.4642
  max_constraint_violation: 4.00976e-06
  feasible: true
  evaluations: 540
  seconds: 0.16466
  nlopt_status: 3
  settings.step_length: 0.328333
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
  constraint.periodicity: -4.00976e-06
  constraint.eigenvalue: -0.240063
  constraint.phase_velocity: -3.31455
  constraint.torque_q31: -0.992745
  constraint.torque_q32: -0.99467
  constraint.torque_q41: -0.997374
  constraint.torque_q42: -0.997603
  constraint.normal_force: -0.576216
  constraint.friction+: -0.184806
  constraint.friction-: -0.387123
  constraint.clearance: -5.27929e-07
  constraint.clearance_mid: -0.99652
  constraint.swing_descent: -3.00805
  constraint.impact_friction+: -0.846522
  constraint.impact_friction-: -0.309392
  constraint.liftoff: -0.26204
