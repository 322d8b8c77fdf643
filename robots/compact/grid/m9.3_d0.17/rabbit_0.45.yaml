format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.35264126811214036
  theta_minus: 0.35152379617085178
bezier:
  degree: 5
  coefficients:
    q31: [-0.69699234668128507, -0.58084969863091074, -0.11253114330658394, -0.24786972743525063, -0.42418676011994161, 0.0022254690281995892]
    q32: [0.0022254690281995892, 0.32348634905802776, 0.85718841527431899, -1.2625115589120337, -1.1855434526001669, -0.69699234668128507]
    q41: [0.17766810008685674, 0.29720482129089665, 8.1640423588158496e-20, 3.7460133736275104e-16, 0.50232115916506459, 0.18673180369734729]
    q42: [0.18673180369734729, -0.13199498025124198, 2.6117982799573678e-17, 1.5107267748734114, 0.95735059122215749, 0.17766810008685674]
properties:
  dtheta_plus: 1.4439021764915507
  step_length: 0.45333333333333337
  step_duration: 0.85489729239708712
  speed: 0.53027812506249783
  max_abs_torque: 39.013366090660725
  min_normal_force_mg: 0.79046667099947465
  max_friction_ratio: 0.40672845265050939
  swing_clearance_mid: 0.051455358040966015
  cost_of_transport: 0.16254492508526561
  torque_cost: 433.43001580476187
  zero_dynamics_eigenvalue: 0.62840782749070256
  impact_friction_ratio: 0.35743103242392216
  liftoff_velocity: 0.44845447818920076
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.17 m) (step 0.453333 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 433.426
  max_constraint_violation: 5.57672e-06
  feasible: true
  evaluations: 430
  seconds: 0.135537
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
  constraint.periodicity: -5.57672e-06
  constraint.eigenvalue: -0.271592
  constraint.phase_velocity: -4.59918
  constraint.torque_q31: -0.932353
  constraint.torque_q32: -0.983213
  constraint.torque_q41: -0.992362
  constraint.torque_q42: -0.996531
  constraint.normal_force: -0.590464
  constraint.friction+: -0.152774
  constraint.friction-: -0.383944
  constraint.clearance: -1.8239e-06
  constraint.clearance_mid: -0.255009
  constraint.swing_descent: -1.8268
  constraint.impact_friction+: -0.901571
  constraint.impact_friction-: -0.228417
  constraint.liftoff: -0.201174
