format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20234161216700969
  theta_minus: 0.24089924428447679
bezier:
  degree: 5
  coefficients:
    q31: [-0.38104506185090414, -0.19728653261382723, -0.10255256358394507, 0.1071887833038072, 0.081439461693822018, 0.1618364867852253]
    q32: [0.1618364867852253, 0.18505066376467191, -0.0043913095532617102, -0.68407702654662939, -0.66882873425594835, -0.38104506185090414]
    q41: [0.27346284090870654, 0.094238288014540345, 0, 3.7498580962826055e-17, 2.2228505808784594e-16, 0.074181456539420654]
    q42: [0.074181456539420654, 0.18971864750071205, 0.72571392920930267, 1.8, 1.0331078046183353, 0.27346284090870654]
properties:
  dtheta_plus: 0.89566475694912673
  step_length: 0.34999999999999992
  step_duration: 0.78170092677860337
  speed: 0.44774156971049417
  max_abs_torque: 14.37788628720992
  min_normal_force_mg: 0.76272466256976446
  max_friction_ratio: 0.32931914146836067
  swing_clearance_mid: 0.11425601711501066
  cost_of_transport: 0.10907666867680996
  torque_cost: 105.64813911636656
  zero_dynamics_eigenvalue: 0.70514271771392023
  impact_friction_ratio: 0.41326827476243244
  liftoff_velocity: 0.40164638549634646
provenance:
  command: rcbf gait library --out gaits/library (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: d53ae2a-dirty
  date: 2026-12-13T12:38:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 105.648
  max_constraint_violation: 2.43097e-06
  feasible: true
  evaluations: 616
  seconds: 0.246361
  nlopt_status: 3
  settings.step_length: 0.35
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.02
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -2.43097e-06
  constraint.eigenvalue: -0.194857
  constraint.phase_velocity: -2.99485
  constraint.torque_q31: -0.990812
  constraint.torque_q32: -0.995318
  constraint.torque_q41: -0.996828
  constraint.torque_q42: -0.998699
  constraint.normal_force: -0.562723
  constraint.friction+: -0.210008
  constraint.friction-: -0.341876
  constraint.clearance: -0.0986844
  constraint.clearance_mid: -1.28512
  constraint.swing_descent: -7.86575
  constraint.impact_friction+: -0.93645
  constraint.impact_friction-: -0.172575
  constraint.liftoff: -0.354813
