format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.39019787856933463
  theta_minus: 0.38349627041722373
bezier:
  degree: 5
  coefficients:
    q31: [-0.83607516110345514, -0.75323859839143614, -0.26196234804580848, -0.33390653977982704, -0.57983720865817612, -0.089709716736028677]
    q32: [-0.089709716736028677, 0.31850753145913513, 0.70894077027031421, -1.4525701237985091, -1.2891537009075595, -0.83607516110345514]
    q41: [0.19409902860600992, 0.40595399741807847, 1.3414323839998467e-19, 5.6177821177063645e-20, 0.66431345890988169, 0.24415137724281108]
    q42: [0.24415137724281108, -0.21686595792846611, 4.3713144599358074e-20, 1.658848996140774, 0.88824368849793167, 0.19409902860600992]
properties:
  dtheta_plus: 1.6494618644624328
  step_length: 0.49499999999999994
  step_duration: 0.79835515044976724
  speed: 0.62002480941111626
  max_abs_torque: 39.678660698656984
  min_normal_force_mg: 0.78791716223652442
  max_friction_ratio: 0.38864184175930555
  swing_clearance_mid: 0.05080359587273553
  cost_of_transport: 0.1664279209105782
  torque_cost: 413.45315489425229
  zero_dynamics_eigenvalue: 0.63557528572084276
  impact_friction_ratio: 0.39552293569994884
  liftoff_velocity: 0.45878435920769589
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0 m) (step 0.495 m, degree 5, started from the neighbouring load's rabbit_0.49.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 413.451
  max_constraint_violation: 3.96085e-06
  feasible: true
  evaluations: 582
  seconds: 0.185383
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
  constraint.periodicity: -3.96085e-06
  constraint.eigenvalue: -0.264425
  constraint.phase_velocity: -7.44761
  constraint.torque_q31: -0.930026
  constraint.torque_q32: -0.988754
  constraint.torque_q41: -0.983946
  constraint.torque_q42: -0.996587
  constraint.normal_force: -0.587916
  constraint.friction+: -0.166533
  constraint.friction-: -0.233783
  constraint.clearance: 6.76938e-07
  constraint.clearance_mid: -0.239112
  constraint.swing_descent: -1.74441
  constraint.impact_friction+: -0.925742
  constraint.impact_friction-: -0.190144
  constraint.liftoff: -0.18856
