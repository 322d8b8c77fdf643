format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.39241959431080192
  theta_minus: 0.38142778264917204
bezier:
  degree: 5
  coefficients:
    q31: [-0.71894344014127776, -0.62309410430653178, -0.12185179469995751, -0.28201965638061427, -0.51311030530829482, 0.010330228630208743]
    q32: [0.010330228630208743, 0.45095080562901557, 0.91454774033908104, -1.4494669705211773, -1.2020929032717829, -0.71894344014127776]
    q41: [0.17956289401959988, 0.39150641729927715, 0, 2.9768267511626e-16, 0.69889523425837596, 0.2611977997188909]
    q42: [0.2611977997188909, -0.23590662384855549, 4.0782958888012304e-17, 1.690051473070882, 0.85425655346261897, 0.17956289401959988]
properties:
  dtheta_plus: 1.694432871952593
  step_length: 0.495
  step_duration: 0.80835521085932027
  speed: 0.61235456065631255
  max_abs_torque: 46.462439871110625
  min_normal_force_mg: 0.84743878442682441
  max_friction_ratio: 0.3762053549511778
  swing_clearance_mid: 0.051772531357222262
  cost_of_transport: 0.20061859907564711
  torque_cost: 538.78629880814924
  zero_dynamics_eigenvalue: 0.66600430856164849
  impact_friction_ratio: 0.39481274359453644
  liftoff_velocity: 0.44735962072238838
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.33 m) (step 0.495 m, degree 5, started from the neighbouring load's rabbit_0.49.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 538.783
  max_constraint_violation: 4.41829e-06
  feasible: true
  evaluations: 529
  seconds: 0.185286
  nlopt_status: 3
  settings.step_length: 0.495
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
  constraint.periodicity: -4.41829e-06
  constraint.eigenvalue: -0.233996
  constraint.phase_velocity: -6.79821
  constraint.torque_q31: -0.904054
  constraint.torque_q32: -0.983883
  constraint.torque_q41: -0.973141
  constraint.torque_q42: -0.994808
  constraint.normal_force: -0.647437
  constraint.friction+: -0.189652
  constraint.friction-: -0.279704
  constraint.clearance: 6.39142e-07
  constraint.clearance_mid: -0.262745
  constraint.swing_descent: -1.75686
  constraint.impact_friction+: -0.925306
  constraint.impact_friction-: -0.190851
  constraint.liftoff: -0.16975
