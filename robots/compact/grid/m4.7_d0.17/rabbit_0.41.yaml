format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.31102559079033265
  theta_minus: 0.32486949088924344
bezier:
  degree: 5
  coefficients:
    q31: [-0.62469075861169443, -0.58016147358164871, -0.11815638329574048, -0.044635084597107043, -0.072219293855630792, 0.098611785317399003]
    q32: [0.098611785317399003, 0.056385295289528861, 0.66717242464459703, -0.77352479975497801, -1.0303027601851142, -0.62469075861169443]
    q41: [0.19463160596124618, 0.29768345923981943, 2.94912308278477e-16, 1.2424194567031352e-16, 0.0189186820586798, 0.034435279026552558]
    q42: [0.034435279026552558, 0.25473455635565495, 0, 1.2508452010093365, 1.0178233717730956, 0.19463160596124618]
properties:
  dtheta_plus: 1.0645473209092624
  step_length: 0.41166666666666663
  step_duration: 0.9603791315219854
  speed: 0.42865015820811031
  max_abs_torque: 24.047832374327189
  min_normal_force_mg: 0.5746433731696563
  max_friction_ratio: 0.54254184322175192
  swing_clearance_mid: 0.0514849887160998
  cost_of_transport: 0.10028009328514076
  torque_cost: 247.21873666098304
  zero_dynamics_eigenvalue: 0.58379907200667691
  impact_friction_ratio: 0.3275272845227043
  liftoff_velocity: 0.38169751169484656
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.17 m) (step 0.411667 m, degree 5, started from the neighbouring load's rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 247.217
  max_constraint_violation: 3.80099e-06
  feasible: true
  evaluations: 482
  seconds: 0.419322
  nlopt_status: 3
  settings.step_length: 0.411667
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
  constraint.periodicity: -3.80099e-06
  constraint.eigenvalue: -0.316201
  constraint.phase_velocity: -2.54451
  constraint.torque_q31: -0.974298
  constraint.torque_q32: -0.982533
  constraint.torque_q41: -0.99132
  constraint.torque_q42: -0.999379
  constraint.normal_force: -0.374641
  constraint.friction+: -0.0330168
  constraint.friction-: -0.417214
  constraint.clearance: 9.56168e-07
  constraint.clearance_mid: -0.255731
  constraint.swing_descent: -2.118
  constraint.impact_friction+: -0.881453
  constraint.impact_friction-: -0.258938
  constraint.liftoff: -0.223242
