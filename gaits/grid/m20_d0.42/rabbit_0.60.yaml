format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37518121064772203
  theta_minus: 0.3972203615861421
bezier:
  degree: 5
  coefficients:
    q31: [-0.7339971578079193, -0.88662263145414599, 0.073961714679795038, -0.087622565740822875, -0.069419216562951316, 0.16366494473832841]
    q32: [0.16366494473832841, 0.00048435514451039552, 1.2165703184378469, -0.99774699281811052, -1.1994874725274083, -0.7339971578079193]
    q41: [0.2679236777513197, 0.54382578966732575, 2.6977728119503184e-16, 3.2880372071106555e-21, 2.2799643454815977e-15, 0.017402617126552531]
    q42: [0.017402617126552531, 0.28125347706003212, 2.7128844024409134e-20, 1.8, 1.2824520415625282, 0.2679236777513197]
properties:
  dtheta_plus: 0.79349692364790181
  step_length: 0.60000000000000009
  step_duration: 1.2726294213366751
  speed: 0.47146481916927929
  max_abs_torque: 64.228188413026004
  min_normal_force_mg: 0.47284120471519286
  max_friction_ratio: 0.59995199099656205
  swing_clearance_mid: 0.12458018184131131
  cost_of_transport: 0.24999442241927541
  torque_cost: 1665.7510381193733
  zero_dynamics_eigenvalue: 0.48465494597299985
  impact_friction_ratio: 0.4421580021956556
  liftoff_velocity: 0.38364452621389544
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.42 m) (step 0.6 m, degree 5, started from the neighbouring load's rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1665.74
  max_constraint_violation: 6.14482e-06
  feasible: true
  evaluations: 461
  seconds: 0.214247
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -6.14482e-06
  constraint.eigenvalue: -0.415345
  constraint.phase_velocity: -1.20656
  constraint.torque_q31: -0.816652
  constraint.torque_q32: -0.91791
  constraint.torque_q41: -0.991257
  constraint.torque_q42: -0.993039
  constraint.normal_force: -0.272836
  constraint.friction+: -2.12619e-05
  constraint.friction-: -0.567382
  constraint.clearance: -0.101207
  constraint.clearance_mid: -1.4916
  constraint.swing_descent: -2.93534
  constraint.impact_friction+: -0.953143
  constraint.impact_friction-: -0.14436
  constraint.liftoff: -0.197761
