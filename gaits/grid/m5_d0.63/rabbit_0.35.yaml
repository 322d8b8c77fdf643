format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20156210905080721
  theta_minus: 0.24198029816867711
bezier:
  degree: 5
  coefficients:
    q31: [-0.36721976535297041, -0.14601411388080363, -0.02769036235599779, 0.033871471608511228, 0.087096403484470494, 0.17122517719464253]
    q32: [0.17122517719464253, 0.1866299026497843, -0.12506107895763538, -0.83039260350443889, -0.72814487635324721, -0.36721976535297041]
    q41: [0.28625844491136493, 0.058064349995036596, 6.4555620138445436e-21, 0, 2.7645066222514392e-21, 0.096453374255107693]
    q42: [0.096453374255107693, 0.25013837869546302, 1.308469137993937, 1.8, 1.162478500660074, 0.28625844491136493]
properties:
  dtheta_plus: 0.90238272473236858
  step_length: 0.35000000000000003
  step_duration: 0.80859770604987513
  speed: 0.43284812383379639
  max_abs_torque: 14.533728677176434
  min_normal_force_mg: 0.78742939210214558
  max_friction_ratio: 0.3385927969025388
  swing_clearance_mid: 0.15869419774851917
  cost_of_transport: 0.15005761809725274
  torque_cost: 132.79998329094357
  zero_dynamics_eigenvalue: 0.68793776419829822
  impact_friction_ratio: 0.34499872501585599
  liftoff_velocity: 0.44591848404161116
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.63 m) (step 0.35 m, degree 5, started from the neighbouring load's rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 132.799
  max_constraint_violation: 4.20764e-06
  feasible: true
  evaluations: 571
  seconds: 0.276114
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -4.20764e-06
  constraint.eigenvalue: -0.212062
  constraint.phase_velocity: -2.4156
  constraint.torque_q31: -0.990925
  constraint.torque_q32: -0.996514
  constraint.torque_q41: -0.997155
  constraint.torque_q42: -0.990612
  constraint.normal_force: -0.587426
  constraint.friction+: -0.219015
  constraint.friction-: -0.376767
  constraint.clearance: -4.25976e-07
  constraint.clearance_mid: -2.17388
  constraint.swing_descent: -4.48073
  constraint.impact_friction+: -0.893329
  constraint.impact_friction-: -0.241059
  constraint.liftoff: -0.368382
