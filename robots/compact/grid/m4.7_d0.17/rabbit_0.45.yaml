format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.35167025822181408
  theta_minus: 0.35271521920316329
bezier:
  degree: 5
  coefficients:
    q31: [-0.7194483519727668, -0.6238510535272187, -0.15857307905075346, -0.23851510887632293, -0.41395789332321631, -0.010595470782527538]
    q32: [-0.010595470782527538, 0.29093081717587616, 0.76224441731708248, -1.2343616144606671, -1.1758905545426166, -0.7194483519727668]
    q41: [0.19280625419737199, 0.33578811642155293, 1.8615751301576114e-19, 6.5160550566378826e-20, 0.48410299392806339, 0.18462207238909159]
    q42: [0.18462207238909159, -0.11040695682258414, 1.5374376864516663e-17, 1.5145500330626291, 0.95243916592007971, 0.19280625419737199]
properties:
  dtheta_plus: 1.4320120987430436
  step_length: 0.45333333333333337
  step_duration: 0.84347396485105353
  speed: 0.53745978207328082
  max_abs_torque: 36.241981039637835
  min_normal_force_mg: 0.72979873978412224
  max_friction_ratio: 0.40791980511959458
  swing_clearance_mid: 0.05071585276416285
  cost_of_transport: 0.14508808150972904
  torque_cost: 361.81668380286789
  zero_dynamics_eigenvalue: 0.61421306009839682
  impact_friction_ratio: 0.35997397741399439
  liftoff_velocity: 0.44477174362858141
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.17 m) (step 0.453333 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 361.814
  max_constraint_violation: 4.11305e-06
  feasible: true
  evaluations: 463
  seconds: 0.445487
  nlopt_status: 3
  settings.step_length: 0.453333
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
  constraint.periodicity: -4.11305e-06
  constraint.eigenvalue: -0.285787
  constraint.phase_velocity: -4.94125
  constraint.torque_q31: -0.941623
  constraint.torque_q32: -0.987425
  constraint.torque_q41: -0.994001
  constraint.torque_q42: -0.997396
  constraint.normal_force: -0.529797
  constraint.friction+: -0.140179
  constraint.friction-: -0.337011
  constraint.clearance: 8.14827e-07
  constraint.clearance_mid: -0.236972
  constraint.swing_descent: -1.85806
  constraint.impact_friction+: -0.903235
  constraint.impact_friction-: -0.225839
  constraint.liftoff: -0.202197
