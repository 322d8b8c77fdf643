format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.35166172923348304
  theta_minus: 0.35306523665802975
bezier:
  degree: 5
  coefficients:
    q31: [-0.69019923769320524, -0.60724323749397091, -0.1492566291457644, -0.21409597979974265, -0.37439792130401311, 0.020238504688885384]
    q32: [0.020238504688885384, 0.32386465932997682, 0.75367302731746955, -1.22737913927169, -1.1232172337982311, -0.69019923769320524]
    q41: [0.20357028535923286, 0.36870243489601351, 2.5362594825927057e-16, 8.8837665187294336e-18, 0.49277666484327448, 0.19310908853668043]
    q42: [0.19310908853668043, -0.10520293645404469, 1.6672999276180618e-18, 1.541432569723717, 0.93390929423395763, 0.20357028535923286]
properties:
  dtheta_plus: 1.4427134456257289
  step_length: 0.45333333333333325
  step_duration: 0.83771524914257844
  speed: 0.54115444812223579
  max_abs_torque: 34.821830918133003
  min_normal_force_mg: 0.70049879615991562
  max_friction_ratio: 0.39263404739887464
  swing_clearance_mid: 0.050199004906878231
  cost_of_transport: 0.14036404576345779
  torque_cost: 339.24156445773167
  zero_dynamics_eigenvalue: 0.61307140109529457
  impact_friction_ratio: 0.3616292653623463
  liftoff_velocity: 0.4357162095135978
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.5 m) (step 0.453333 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 339.239
  max_constraint_violation: 5.25568e-06
  feasible: true
  evaluations: 667
  seconds: 0.213386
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
  constraint.periodicity: -5.25568e-06
  constraint.eigenvalue: -0.286929
  constraint.phase_velocity: -5.0398
  constraint.torque_q31: -0.946108
  constraint.torque_q32: -0.988836
  constraint.torque_q41: -0.994118
  constraint.torque_q42: -0.997581
  constraint.normal_force: -0.500497
  constraint.friction+: -0.145259
  constraint.friction-: -0.314669
  constraint.clearance: -2.17435e-06
  constraint.clearance_mid: -0.224366
  constraint.swing_descent: -1.88333
  constraint.impact_friction+: -0.904314
  constraint.impact_friction-: -0.224163
  constraint.liftoff: -0.194436
