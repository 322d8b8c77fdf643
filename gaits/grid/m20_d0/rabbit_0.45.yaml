format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27177292283818144
  theta_minus: 0.30094502163290759
bezier:
  degree: 5
  coefficients:
    q31: [-0.706860952295843, -0.53414915441020994, -0.27018515038190671, -0.017844834889761168, -0.15573379630524975, -0.0177314983635396]
    q32: [-0.0177314983635396, 0.011948188078773948, 0.24059860198334349, -0.89367512997198351, -1.1876959169850336, -0.706860952295843]
    q41: [0.26356523401962412, 0.10893458105227244, 5.640688857297925e-17, 6.6665728113649708e-18, 5.65792597777455e-17, 0.030742215097195394]
    q42: [0.030742215097195394, 0.11944975570400868, 0.12266380032100177, 1.8, 1.441315763576952, 0.26356523401962412]
properties:
  dtheta_plus: 0.99707595660867943
  step_length: 0.44999999999999996
  step_duration: 0.94852280324761074
  speed: 0.47442191000497014
  max_abs_torque: 28.130202457555626
  min_normal_force_mg: 1.2454539085153236
  max_friction_ratio: 0.39079962921017813
  swing_clearance_mid: 0.092260608152617107
  cost_of_transport: 0.18736214316913624
  torque_cost: 324.70407353403937
  zero_dynamics_eigenvalue: 0.626234782757491
  impact_friction_ratio: 0.34023615765263243
  liftoff_velocity: 0.47727642557069316
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0 m) (step 0.45 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 324.703
  max_constraint_violation: 1.79485e-06
  feasible: true
  evaluations: 570
  seconds: 0.28294
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -1.79485e-06
  constraint.eigenvalue: -0.273765
  constraint.phase_velocity: -2.58263
  constraint.torque_q31: -0.964831
  constraint.torque_q32: -0.969967
  constraint.torque_q41: -0.992691
  constraint.torque_q42: -0.987787
  constraint.normal_force: -1.04545
  constraint.friction+: -0.260549
  constraint.friction-: -0.532777
  constraint.clearance: -0.0333261
  constraint.clearance_mid: -0.845212
  constraint.swing_descent: -3.86313
  constraint.impact_friction+: -0.890126
  constraint.impact_friction-: -0.24592
  constraint.liftoff: -0.361472
