format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.23873227927860555
  theta_minus: 0.265898846687735
bezier:
  degree: 5
  coefficients:
    q31: [-0.45633349358835457, -0.26965915675771995, -0.046357551828177621, -0.0084128715396872798, 0.038991819555083934, 0.15580647171763357]
    q32: [0.15580647171763357, 0.14821398140068581, 0.32177854081998186, -0.95970860622131948, -0.88919666803605002, -0.45633349358835457]
    q41: [0.24155125631423527, 0.095052431274686211, 0, 9.4406966691367184e-20, 3.7525849702629851e-17, 0.044548735795996219]
    q42: [0.044548735795996219, 0.22089540867429644, 0.35186889486179262, 1.7999999999999998, 1.223163396088552, 0.24155125631423527]
properties:
  dtheta_plus: 1.0406949091417534
  step_length: 0.32833333333333331
  step_duration: 0.76935946149369039
  speed: 0.42676193608626467
  max_abs_torque: 12.643700336913449
  min_normal_force_mg: 0.71004342787541197
  max_friction_ratio: 0.37202196600762311
  swing_clearance_mid: 0.082549747081755276
  cost_of_transport: 0.10094094745638686
  torque_cost: 83.971346437273738
  zero_dynamics_eigenvalue: 0.65505904597928266
  impact_friction_ratio: 0.28383194464811251
  liftoff_velocity: 0.38005114772001375
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact (step 0.328333 m, degree 5, started from rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 83.9705
  max_constraint_violation: 3.83057e-06
  feasible: true
  evaluations: 582
  seconds: 0.181234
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
  constraint.periodicity: -3.83057e-06
  constraint.eigenvalue: -0.244941
  constraint.phase_velocity: -3.49045
  constraint.torque_q31: -0.992895
  constraint.torque_q32: -0.995001
  constraint.torque_q41: -0.9973
  constraint.torque_q42: -0.997979
  constraint.normal_force: -0.510042
  constraint.friction+: -0.161873
  constraint.friction-: -0.37006
  constraint.clearance: -4.0526e-07
  constraint.clearance_mid: -1.01341
  constraint.swing_descent: -3.01152
  constraint.impact_friction+: -0.850247
  constraint.impact_friction-: -0.304154
  constraint.liftoff: -0.257473
