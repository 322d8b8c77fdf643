format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.24029541982404631
  theta_minus: 0.2640884872598821
bezier:
  degree: 5
  coefficients:
    q31: [-0.44181281914312404, -0.24011395226096566, -0.010543586531521952, -0.013918102937983869, 0.032275616233051876, 0.16477409845035462]
    q32: [0.16477409845035462, 0.16429586260988069, 0.46133667489294272, -0.97546152259661012, -0.92522522558996634, -0.44181281914312404]
    q41: [0.22540175003903704, 0.060782671464894189, 6.8514002624813828e-17, 0.00053036025516908032, 1.4935639462937237e-16, 0.038108449442825994]
    q42: [0.038108449442825994, 0.21087964249112198, 0.19778394394746723, 1.8, 1.2865865507181287, 0.22540175003903704]
properties:
  dtheta_plus: 1.0157616870861943
  step_length: 0.32833333333333337
  step_duration: 0.83259533158353827
  speed: 0.39434923651189141
  max_abs_torque: 13.215082593559709
  min_normal_force_mg: 0.85086598513040079
  max_friction_ratio: 0.35609293298548211
  swing_clearance_mid: 0.077278382006206348
  cost_of_transport: 0.11530823063486827
  torque_cost: 102.72790220606068
  zero_dynamics_eigenvalue: 0.66742111875493537
  impact_friction_ratio: 0.27159320634826251
  liftoff_velocity: 0.37193053548011912
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.17 m) (step 0.328333 m, degree 5, started from the neighbouring load's rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 102.726
  max_constraint_violation: 7.41644e-06
  feasible: true
  evaluations: 810
  seconds: 0.255246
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
  constraint.periodicity: -7.41644e-06
  constraint.eigenvalue: -0.232579
  constraint.phase_velocity: -2.43149
  constraint.torque_q31: -0.992238
  constraint.torque_q32: -0.992474
  constraint.torque_q41: -0.99716
  constraint.torque_q42: -0.996869
  constraint.normal_force: -0.650863
  constraint.friction+: -0.20753
  constraint.friction-: -0.439593
  constraint.clearance: 2.48604e-07
  constraint.clearance_mid: -0.884839
  constraint.swing_descent: -2.91326
  constraint.impact_friction+: -0.841123
  constraint.impact_friction-: -0.316926
  constraint.liftoff: -0.255237
