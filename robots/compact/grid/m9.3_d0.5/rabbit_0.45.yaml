format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.35503378698630661
  theta_minus: 0.34996493054299016
bezier:
  degree: 5
  coefficients:
    q31: [-0.60755763578296296, -0.49858105843898831, -0.060135342031273416, -0.20482224713290043, -0.36413027588868468, 0.077482125852477185]
    q32: [0.077482125852477185, 0.44962838034997454, 0.91787853152646226, -1.3265604887495579, -1.0751480331600443, -0.60755763578296296]
    q41: [0.18672533924089912, 0.33579581971064215, 2.8062899050127921e-17, 2.3099683176113452e-16, 0.58165345346809505, 0.22328470429367991]
    q42: [0.22328470429367991, -0.17054117695600945, 1.38727070493441e-17, 1.6158754828913926, 0.90911520048319949, 0.18672533924089912]
properties:
  dtheta_plus: 1.5463659069201703
  step_length: 0.45333333333333337
  step_duration: 0.83545782383629608
  speed: 0.54261665927275082
  max_abs_torque: 39.896284283385171
  min_normal_force_mg: 0.84640651336814665
  max_friction_ratio: 0.34167600986186802
  swing_clearance_mid: 0.05015341882254537
  cost_of_transport: 0.18325457311628279
  torque_cost: 496.78454324345495
  zero_dynamics_eigenvalue: 0.66116112539695926
  impact_friction_ratio: 0.35622853065664856
  liftoff_velocity: 0.42434203626362338
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.5 m) (step 0.453333 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 496.78
  max_constraint_violation: 5.60115e-06
  feasible: true
  evaluations: 482
  seconds: 0.235647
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
  constraint.periodicity: -5.60115e-06
  constraint.eigenvalue: -0.238839
  constraint.phase_velocity: -4.76537
  constraint.torque_q31: -0.929256
  constraint.torque_q32: -0.982144
  constraint.torque_q41: -0.984487
  constraint.torque_q42: -0.995285
  constraint.normal_force: -0.646403
  constraint.friction+: -0.218647
  constraint.friction-: -0.381939
  constraint.clearance: 6.67622e-07
  constraint.clearance_mid: -0.223254
  constraint.swing_descent: -1.8428
  constraint.impact_friction+: -0.900781
  constraint.impact_friction-: -0.229636
  constraint.liftoff: -0.172149
