format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.24047916690972804
  theta_minus: 0.26389110872555954
bezier:
  degree: 5
  coefficients:
    q31: [-0.42823984297731882, -0.22739122425963212, 0.0092082843115649949, -0.024262332301773954, 0.041168152611610311, 0.17642858307834808]
    q32: [0.17642858307834808, 0.17043248210881595, 0.53007919849526508, -0.99958838517827364, -0.90589113916012309, -0.42823984297731882]
    q41: [0.22400661870985245, 0.066006153847526255, 1.3044019553922276e-16, 1.9394662430351952e-17, 0, 0.040204027575209189]
    q42: [0.040204027575209189, 0.22851634488011946, 0.1150856964965789, 1.8, 1.2525538223606687, 0.22400661870985245]
properties:
  dtheta_plus: 1.0058498208593034
  step_length: 0.32833333333333331
  step_duration: 0.85830560693160363
  speed: 0.38253662877387845
  max_abs_torque: 14.339006157173813
  min_normal_force_mg: 0.81822258596963415
  max_friction_ratio: 0.36069415267659743
  swing_clearance_mid: 0.072887670974479846
  cost_of_transport: 0.11744897536491451
  torque_cost: 110.52365380065369
  zero_dynamics_eigenvalue: 0.66550724679718609
  impact_friction_ratio: 0.27094129406826178
  liftoff_velocity: 0.3675060586808756
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.33 m) (step 0.328333 m, degree 5, started from the neighbouring load's rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 110.522
  max_constraint_violation: 4.68556e-06
  feasible: true
  evaluations: 519
  seconds: 0.170555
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
  constraint.periodicity: -4.68556e-06
  constraint.eigenvalue: -0.234493
  constraint.phase_velocity: -2.02369
  constraint.torque_q31: -0.992555
  constraint.torque_q32: -0.990862
  constraint.torque_q41: -0.997068
  constraint.torque_q42: -0.996877
  constraint.normal_force: -0.61822
  constraint.friction+: -0.195804
  constraint.friction-: -0.453892
  constraint.clearance: -3.38782e-07
  constraint.clearance_mid: -0.777748
  constraint.swing_descent: -2.89801
  constraint.impact_friction+: -0.840633
  constraint.impact_friction-: -0.317607
  constraint.liftoff: -0.245427
