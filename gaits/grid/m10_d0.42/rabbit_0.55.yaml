format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3381318268939314
  theta_minus: 0.36764306814923303
bezier:
  degree: 5
  coefficients:
    q31: [-0.69785527112835888, -0.70422107895175379, -0.13450294822923209, 0.032824488239515698, -0.046321737987914065, 0.14288801847864602]
    q32: [0.14288801847864602, 0.084218003527543245, 0.64645925210520971, -0.83610138645909982, -1.1127054155571048, -0.69785527112835888]
    q41: [0.29545176442055648, 0.40780801964409519, 5.0842170724985825e-20, 4.1020989620752112e-17, 2.757928166152451e-17, 0.025514975292875618]
    q42: [0.025514975292875618, 0.20111205258302431, 0, 1.8, 1.2540745812689806, 0.29545176442055648]
properties:
  dtheta_plus: 0.91135727755826357
  step_length: 0.55000000000000004
  step_duration: 1.1118754270082754
  speed: 0.4946597313332895
  max_abs_torque: 38.80745924163692
  min_normal_force_mg: 0.52707579032627905
  max_friction_ratio: 0.59996462364171421
  swing_clearance_mid: 0.0969386885732198
  cost_of_transport: 0.17985198264549832
  torque_cost: 696.05814706153205
  zero_dynamics_eigenvalue: 0.52530508375945251
  impact_friction_ratio: 0.42138551625251514
  liftoff_velocity: 0.42795884503072124
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.42 m) (step 0.55 m, degree 5, started from the neighbouring load's rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 696.054
  max_constraint_violation: 4.82053e-06
  feasible: true
  evaluations: 546
  seconds: 0.268698
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -4.82053e-06
  constraint.eigenvalue: -0.374695
  constraint.phase_velocity: -2.33857
  constraint.torque_q31: -0.933098
  constraint.torque_q32: -0.946566
  constraint.torque_q41: -0.987445
  constraint.torque_q42: -0.993458
  constraint.normal_force: -0.327073
  constraint.friction+: -1.74133e-05
  constraint.friction-: -0.506443
  constraint.clearance: -0.0962652
  constraint.clearance_mid: -0.938774
  constraint.swing_descent: -3.32615
  constraint.impact_friction+: -0.941233
  constraint.impact_friction-: -0.164598
  constraint.liftoff: -0.251549
