format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.35404445064597451
  theta_minus: 0.35085050722930444
bezier:
  degree: 5
  coefficients:
    q31: [-0.62590626732846699, -0.52306932482493951, -0.079498552859338129, -0.20532505421516042, -0.36202885234885784, 0.066268593036533985]
    q32: [0.066268593036533985, 0.41874552914818758, 0.87946056691870045, -1.2960781722283989, -1.0837687558253686, -0.62590626732846699]
    q41: [0.1910203483179588, 0.34336094650736215, 0, 1.229610301646767e-19, 0.55545646590735109, 0.21432059587557223]
    q42: [0.21432059587557223, -0.15116145085206112, 0, 1.5938508780289495, 0.91518127691162343, 0.1910203483179588]
properties:
  dtheta_plus: 1.5109831328385275
  step_length: 0.45333333333333337
  step_duration: 0.84064682988480854
  speed: 0.53926728468773544
  max_abs_torque: 38.056447786884647
  min_normal_force_mg: 0.79921880595107553
  max_friction_ratio: 0.35597133523709723
  swing_clearance_mid: 0.050241126253667667
  cost_of_transport: 0.16846853813173862
  torque_cost: 440.29349258369251
  zero_dynamics_eigenvalue: 0.64614910827602101
  impact_friction_ratio: 0.35768586028916355
  liftoff_velocity: 0.42850237669093444
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.5 m) (step 0.453333 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 440.29
  max_constraint_violation: 5.36625e-06
  feasible: true
  evaluations: 532
  seconds: 0.170777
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
  constraint.periodicity: -5.36625e-06
  constraint.eigenvalue: -0.253851
  constraint.phase_velocity: -4.7382
  constraint.torque_q31: -0.93563
  constraint.torque_q32: -0.984218
  constraint.torque_q41: -0.988684
  constraint.torque_q42: -0.996076
  constraint.normal_force: -0.599216
  constraint.friction+: -0.195032
  constraint.friction-: -0.360664
  constraint.clearance: 6.81077e-07
  constraint.clearance_mid: -0.225393
  constraint.swing_descent: -1.85579
  constraint.impact_friction+: -0.901738
  constraint.impact_friction-: -0.228158
  constraint.liftoff: -0.179249
