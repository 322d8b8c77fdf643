format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33613750609795029
  theta_minus: 0.37024619134346176
bezier:
  degree: 5
  coefficients:
    q31: [-0.71243184910217927, -0.70741900133626279, -0.19863958023030198, 0.012247693383069325, -0.032216649421464939, 0.13893647776893012]
    q32: [0.13893647776893012, 0.11100011964406124, 0.52312778498128487, -0.85373726303572073, -1.0863671373080028, -0.71243184910217927]
    q41: [0.31772178242716564, 0.45359256705294437, 8.1050465140395864e-19, 0, 1.0578001555195879e-16, 0.027752523567770991]
    q42: [0.027752523567770991, 0.18863127168298932, 0, 1.8, 1.2349965879568097, 0.31772178242716564]
properties:
  dtheta_plus: 0.95797288822962212
  step_length: 0.55000000000000004
  step_duration: 1.0468376783840678
  speed: 0.52539186481040467
  max_abs_torque: 34.618111191589691
  min_normal_force_mg: 0.50468015080859174
  max_friction_ratio: 0.59996333890515707
  swing_clearance_mid: 0.092964424788915756
  cost_of_transport: 0.16421527774899886
  torque_cost: 567.10211933581172
  zero_dynamics_eigenvalue: 0.5200867161056576
  impact_friction_ratio: 0.43462140039963915
  liftoff_velocity: 0.43736595833715941
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.63 m) (step 0.55 m, degree 5, started from the neighbouring load's rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 567.098
  max_constraint_violation: 4.99635e-06
  feasible: true
  evaluations: 919
  seconds: 0.443743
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
  constraint.periodicity: -4.99635e-06
  constraint.eigenvalue: -0.379913
  constraint.phase_velocity: -3.22275
  constraint.torque_q31: -0.946787
  constraint.torque_q32: -0.960625
  constraint.torque_q41: -0.988803
  constraint.torque_q42: -0.995867
  constraint.normal_force: -0.304678
  constraint.friction+: -1.74542e-05
  constraint.friction-: -0.441924
  constraint.clearance: -0.0852863
  constraint.clearance_mid: -0.859288
  constraint.swing_descent: -3.41412
  constraint.impact_friction+: -0.948876
  constraint.impact_friction-: -0.151673
  constraint.liftoff: -0.26038
