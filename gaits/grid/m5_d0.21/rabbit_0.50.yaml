format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30274369065930101
  theta_minus: 0.33660266464578753
bezier:
  degree: 5
  coefficients:
    q31: [-0.69414640106937342, -0.62637412740242526, -0.29887535844810703, 0.12109563359633838, -0.071224919975547099, 0.077880801991634135]
    q32: [0.077880801991634135, 0.054052394448844951, 0.28252511744928888, -0.70831391086374973, -1.067665159334968, -0.69414640106937342]
    q41: [0.30100067862638552, 0.29295417438252336, 5.8974241200942295e-18, 1.233761932949249e-17, 5.5460344501015617e-17, 0.035638983114547565]
    q42: [0.035638983114547565, 0.16777045217335673, 1.0283054844144853e-16, 1.8, 1.2224820888232155, 0.30100067862638552]
properties:
  dtheta_plus: 0.97885592532455357
  step_length: 0.5
  step_duration: 0.98275065772378101
  speed: 0.50877605226750566
  max_abs_torque: 30.785646966628679
  min_normal_force_mg: 0.61944002530846998
  max_friction_ratio: 0.53808674956538649
  swing_clearance_mid: 0.085464186898509376
  cost_of_transport: 0.14640884913717295
  torque_cost: 354.05111783958375
  zero_dynamics_eigenvalue: 0.56371938676548716
  impact_friction_ratio: 0.41039918447241475
  liftoff_velocity: 0.45625438828707693
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.21 m) (step 0.5 m, degree 5, started from the neighbouring load's rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 354.049
  max_constraint_violation: 3.35878e-06
  feasible: true
  evaluations: 583
  seconds: 0.267538
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -3.35878e-06
  constraint.eigenvalue: -0.336281
  constraint.phase_velocity: -3.36495
  constraint.torque_q31: -0.957877
  constraint.torque_q32: -0.961656
  constraint.torque_q41: -0.987953
  constraint.torque_q42: -0.994969
  constraint.normal_force: -0.419438
  constraint.friction+: -0.0383507
  constraint.friction-: -0.412534
  constraint.clearance: -0.0549288
  constraint.clearance_mid: -0.709284
  constraint.swing_descent: -3.45715
  constraint.impact_friction+: -0.934743
  constraint.impact_friction-: -0.175404
  constraint.liftoff: -0.301588
