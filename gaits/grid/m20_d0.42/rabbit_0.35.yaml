format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20423184123300545
  theta_minus: 0.23884727005849965
bezier:
  degree: 5
  coefficients:
    q31: [-0.35538012489515142, -0.11479292192006596, 0.022732670076214434, -0.013958667420473731, 0.061003607484288153, 0.1797754702064937]
    q32: [0.1797754702064937, 0.20691462298403149, -0.045539073726849809, -0.91454147767295502, -0.78466234816415481, -0.35538012489515142]
    q41: [0.26092322366504728, 0.012833844598015565, 9.9673615499197458e-17, 1.5462440252134367e-16, 4.3066699209204379e-16, 0.076770256044767254]
    q42: [0.076770256044767254, 0.22832460617060421, 1.3856250526724936, 1.7999999999999998, 1.2197699955899366, 0.26092322366504728]
properties:
  dtheta_plus: 0.87477426628939547
  step_length: 0.34999999999999998
  step_duration: 0.91134194530934942
  speed: 0.38404904086928054
  max_abs_torque: 23.544574759733827
  min_normal_force_mg: 1.0908649215824482
  max_friction_ratio: 0.31711159602772415
  swing_clearance_mid: 0.1660944131484049
  cost_of_transport: 0.20572506606091606
  torque_cost: 220.92498764573631
  zero_dynamics_eigenvalue: 0.70072696146416147
  impact_friction_ratio: 0.29514848319105264
  liftoff_velocity: 0.42783511404230928
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.42 m) (step 0.35 m, degree 5, started from the neighbouring load's rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 220.923
  max_constraint_violation: 4.89433e-06
  feasible: true
  evaluations: 537
  seconds: 0.247457
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -4.89433e-06
  constraint.eigenvalue: -0.199273
  constraint.phase_velocity: -1.21809
  constraint.torque_q31: -0.988783
  constraint.torque_q32: -0.992959
  constraint.torque_q41: -0.996926
  constraint.torque_q42: -0.975362
  constraint.normal_force: -0.89086
  constraint.friction+: -0.30859
  constraint.friction-: -0.527164
  constraint.clearance: -4.05163e-07
  constraint.clearance_mid: -2.32189
  constraint.swing_descent: -4.37941
  constraint.impact_friction+: -0.858535
  constraint.impact_friction-: -0.292382
  constraint.liftoff: -0.331577
