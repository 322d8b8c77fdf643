format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30217963638438849
  theta_minus: 0.33730019990575771
bezier:
  degree: 5
  coefficients:
    q31: [-0.78841033661066318, -0.71774105598588189, -0.39200188377642842, 0.055509256528550592, -0.14730202992180164, -0.01367550399755646]
    q32: [-0.01367550399755646, -0.032011035525834605, 0.18284485999655853, -0.77695156498356766, -1.1594102105048278, -0.78841033661066318]
    q41: [0.30653892612981354, 0.29416698195497754, 6.2455127332848581e-17, 3.6225058055224663e-17, 7.2960029944696414e-17, 0.036028933483892502]
    q42: [0.036028933483892502, 0.15685568998090066, 0, 1.8, 1.2708703349505392, 0.30653892612981354]
properties:
  dtheta_plus: 1.0194280674131404
  step_length: 0.49999999999999989
  step_duration: 0.94963913029815805
  speed: 0.52651579326034614
  max_abs_torque: 31.400698449976687
  min_normal_force_mg: 0.69714295684276639
  max_friction_ratio: 0.5179331013092382
  swing_clearance_mid: 0.086137530918880212
  cost_of_transport: 0.1499680799610954
  torque_cost: 349.46362182448689
  zero_dynamics_eigenvalue: 0.5564018493189723
  impact_friction_ratio: 0.40846516750141143
  liftoff_velocity: 0.4747375826639576
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0 m) (step 0.5 m, degree 5, started from the neighbouring load's rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 349.462
  max_constraint_violation: 2.86503e-06
  feasible: true
  evaluations: 583
  seconds: 0.271077
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -2.86503e-06
  constraint.eigenvalue: -0.343598
  constraint.phase_velocity: -3.764
  constraint.torque_q31: -0.956177
  constraint.torque_q32: -0.963217
  constraint.torque_q41: -0.988522
  constraint.torque_q42: -0.995251
  constraint.normal_force: -0.497142
  constraint.friction+: -0.0572118
  constraint.friction-: -0.406004
  constraint.clearance: -0.0542177
  constraint.clearance_mid: -0.722751
  constraint.swing_descent: -3.58017
  constraint.impact_friction+: -0.933586
  constraint.impact_friction-: -0.177313
  constraint.liftoff: -0.317877
