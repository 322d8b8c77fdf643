format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.27715621240780125
  theta_minus: 0.29241820018846965
bezier:
  degree: 5
  coefficients:
    q31: [-0.51663472516360076, -0.38933358207007757, -0.046047839730568314, -0.022575145038399431, -0.016619549906019611, 0.14117584607117087]
    q32: [0.14117584607117087, 0.12843321206000904, 0.6316815480002107, -0.77516928396331919, -0.95961087760212016, -0.51663472516360076]
    q41: [0.19212090447435665, 0.16355542247802121, 1.9086961836049601e-16, 2.1439628024849497e-20, 0.0037649396049226837, 0.030403436680587141]
    q42: [0.030403436680587141, 0.22280412793522439, 1.1617536917602994e-17, 1.2994390402161875, 1.1008875546820636, 0.19212090447435665]
properties:
  dtheta_plus: 1.0319435472881584
  step_length: 0.37
  step_duration: 0.94641241233613171
  speed: 0.39095007121334041
  max_abs_torque: 19.211910131296538
  min_normal_force_mg: 0.7451156474729288
  max_friction_ratio: 0.43372071705958243
  swing_clearance_mid: 0.04891060586845114
  cost_of_transport: 0.10333780528639815
  torque_cost: 181.11191284580204
  zero_dynamics_eigenvalue: 0.63767731184038468
  impact_friction_ratio: 0.29691592679531426
  liftoff_velocity: 0.36432478991060102
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.17 m) (step 0.37 m, degree 5, started from the neighbouring load's rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 181.11
  max_constraint_violation: 3.64066e-06
  feasible: true
  evaluations: 534
  seconds: 0.168771
  nlopt_status: 3
  settings.step_length: 0.37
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
  constraint.periodicity: -3.64066e-06
  constraint.eigenvalue: -0.262323
  constraint.phase_velocity: -1.90906
  constraint.torque_q31: -0.983595
  constraint.torque_q32: -0.986949
  constraint.torque_q41: -0.994011
  constraint.torque_q42: -0.998315
  constraint.normal_force: -0.545113
  constraint.friction+: -0.123896
  constraint.friction-: -0.47939
  constraint.clearance: 9.14837e-07
  constraint.clearance_mid: -0.192942
  constraint.swing_descent: -2.12481
  constraint.impact_friction+: -0.859816
  constraint.impact_friction-: -0.290547
  constraint.liftoff: -0.233577
