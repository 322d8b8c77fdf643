format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.23995835486538855
  theta_minus: 0.26448875521087567
bezier:
  degree: 5
  coefficients:
    q31: [-0.43505947445065496, -0.23761389183826262, -0.0066033796316149491, -0.018092295261709461, 0.041987525097142181, 0.17197035480306291]
    q32: [0.17197035480306291, 0.16605460284818205, 0.46545331786344141, -0.98638596816935498, -0.90004607978143902, -0.43505947445065496]
    q41: [0.22933754379181984, 0.073571384334302936, 4.2912928035416757e-18, 5.2868505302073141e-21, 0, 0.041352244797395098]
    q42: [0.041352244797395098, 0.22531896702945661, 0.18832529281102864, 1.8, 1.2451869158022071, 0.22933754379181984]
properties:
  dtheta_plus: 1.0162893741527612
  step_length: 0.32833333333333337
  step_duration: 0.82844204120744702
  speed: 0.39632625700017637
  max_abs_torque: 13.13316219212594
  min_normal_force_mg: 0.78469821310588228
  max_friction_ratio: 0.36357306349805102
  swing_clearance_mid: 0.075734408410316256
  cost_of_transport: 0.1119476184707066
  torque_cost: 100.75555528559011
  zero_dynamics_eigenvalue: 0.66304346012140947
  impact_friction_ratio: 0.27445206049877618
  liftoff_velocity: 0.37165288441658711
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.33 m) (step 0.328333 m, degree 5, started from the neighbouring load's rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 100.754
  max_constraint_violation: 4.23963e-06
  feasible: true
  evaluations: 552
  seconds: 0.175559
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
  constraint.periodicity: -4.23963e-06
  constraint.eigenvalue: -0.236957
  constraint.phase_velocity: -2.44681
  constraint.torque_q31: -0.992706
  constraint.torque_q32: -0.992334
  constraint.torque_q41: -0.997161
  constraint.torque_q42: -0.997224
  constraint.normal_force: -0.584696
  constraint.friction+: -0.185522
  constraint.friction-: -0.425245
  constraint.clearance: -3.91067e-07
  constraint.clearance_mid: -0.847181
  constraint.swing_descent: -2.93936
  constraint.impact_friction+: -0.843269
  constraint.impact_friction-: -0.313939
  constraint.liftoff: -0.249657
