format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.17364498144798834
  theta_minus: 0.20153077943715286
bezier:
  degree: 5
  coefficients:
    q31: [-0.31402772744948276, -0.060981188169604184, 0.038780242758262792, -0.0059353438614896843, 0.072996783681873859, 0.12247675485048284]
    q32: [0.12247675485048284, 0.065773174003245713, -0.29060083583449919, -0.97978177726398652, -0.80136430432942896, -0.31402772744948276]
    q41: [0.24561161129683387, -0.040093946550769449, 3.4011102967131266e-19, 1.3444110807200378e-19, 2.3822988528416167e-18, 0.13326194861127108]
    q42: [0.13326194861127108, 0.38914328520349517, 1.7999999999999994, 1.8, 1.3503228250163959, 0.24561161129683387]
properties:
  dtheta_plus: 0.88993679723122976
  step_length: 0.24500000000000005
  step_duration: 0.67607972625203494
  speed: 0.36238329665378372
  max_abs_torque: 15.844220105143361
  min_normal_force_mg: 0.74864026969649589
  max_friction_ratio: 0.29188243974201677
  swing_clearance_mid: 0.17351833362729618
  cost_of_transport: 0.16279272747891702
  torque_cost: 74.183399888784834
  zero_dynamics_eigenvalue: 0.71493749175469601
  impact_friction_ratio: 0.20819862792171864
  liftoff_velocity: 0.39458913952438945
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.33 m) (step 0.245 m, degree 5, started from the neighbouring load's rabbit_0.24.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 74.1824
  max_constraint_violation: 6.27843e-06
  feasible: true
  evaluations: 504
  seconds: 0.160275
  nlopt_status: 3
  settings.step_length: 0.245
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
  constraint.periodicity: -6.27843e-06
  constraint.eigenvalue: -0.185063
  constraint.phase_velocity: -2.54024
  constraint.torque_q31: -0.997946
  constraint.torque_q32: -0.997454
  constraint.torque_q41: -0.999334
  constraint.torque_q42: -0.988842
  constraint.normal_force: -0.548631
  constraint.friction+: -0.267899
  constraint.friction-: -0.395084
  constraint.clearance: -5.36498e-07
  constraint.clearance_mid: -3.23215
  constraint.swing_descent: -5.1581
  constraint.impact_friction+: -0.791232
  constraint.impact_friction-: -0.383576
  constraint.liftoff: -0.309871
