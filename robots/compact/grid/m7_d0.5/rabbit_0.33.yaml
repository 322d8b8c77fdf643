format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.24036050467140563
  theta_minus: 0.26402787670530137
bezier:
  degree: 5
  coefficients:
    q31: [-0.41797621591265877, -0.2158102661991394, 0.015561489087576152, -0.032934546537621116, 0.054208560903243358, 0.18718949337675958]
    q32: [0.18718949337675958, 0.1799480707832728, 0.5775624597188127, -1.0346663408796106, -0.89260965306777273, -0.41797621591265877]
    q41: [0.22525411683226859, 0.069917484912127736, 6.3601386396760321e-17, 3.3055766276854528e-16, 0, 0.040574332589108614]
    q42: [0.040574332589108614, 0.23633028087283178, 0.042695016982876671, 1.7999999999999998, 1.2394998114564586, 0.22525411683226859]
properties:
  dtheta_plus: 1.0059503393647922
  step_length: 0.32833333333333331
  step_duration: 0.87933466397612914
  speed: 0.3733883659819493
  max_abs_torque: 15.425451776851041
  min_normal_force_mg: 0.81713530805430856
  max_friction_ratio: 0.35592750436737469
  swing_clearance_mid: 0.068674979644730128
  cost_of_transport: 0.12032684350999004
  torque_cost: 115.87751666086005
  zero_dynamics_eigenvalue: 0.66417021192996306
  impact_friction_ratio: 0.26751526653580182
  liftoff_velocity: 0.3675501086750218
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.5 m) (step 0.328333 m, degree 5, started from the neighbouring load's rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 115.875
  max_constraint_violation: 8.64665e-06
  feasible: true
  evaluations: 551
  seconds: 0.175741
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
  constraint.periodicity: -8.64665e-06
  constraint.eigenvalue: -0.23583
  constraint.phase_velocity: -1.73208
  constraint.torque_q31: -0.993534
  constraint.torque_q32: -0.989424
  constraint.torque_q41: -0.997418
  constraint.torque_q42: -0.996818
  constraint.normal_force: -0.617131
  constraint.friction+: -0.199437
  constraint.friction-: -0.463773
  constraint.clearance: -5.66841e-08
  constraint.clearance_mid: -0.675
  constraint.swing_descent: -2.99348
  constraint.impact_friction+: -0.838046
  constraint.impact_friction-: -0.32119
  constraint.liftoff: -0.240835
