format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27136532644433292
  theta_minus: 0.30145881988324286
bezier:
  degree: 5
  coefficients:
    q31: [-0.47652256373248708, -0.31664781725901753, -0.0081783107534632252, -0.037384740325303804, 0.04988345791650893, 0.21210607840144513]
    q32: [0.21210607840144513, 0.25131977201011474, 0.60841232270216872, -0.98750336877047951, -0.88662182114903032, -0.47652256373248708]
    q41: [0.26841328374980866, 0.1997365347172903, 2.5453868590904171e-17, 4.7525786035098043e-17, 1.0000000000028411e-06, 0.036804292137095768]
    q42: [0.036804292137095768, 0.17698864476575188, 2.0284236458616437e-17, 1.8, 1.1541315424984397, 0.26841328374980866]
properties:
  dtheta_plus: 0.94178792508695586
  step_length: 0.44999999999999996
  step_duration: 1.063667874819979
  speed: 0.4230643894139986
  max_abs_torque: 28.327736386476872
  min_normal_force_mg: 0.77640681669598022
  max_friction_ratio: 0.45012791668508734
  swing_clearance_mid: 0.078121252486990089
  cost_of_transport: 0.18742772123176737
  torque_cost: 435.65793820887347
  zero_dynamics_eigenvalue: 0.61949441273115236
  impact_friction_ratio: 0.34508811914198267
  liftoff_velocity: 0.42932780432152434
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.63 m) (step 0.45 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:57:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 435.652
  max_constraint_violation: 8.5338e-06
  feasible: true
  evaluations: 551
  seconds: 0.261942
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
  constraint.periodicity: -8.5338e-06
  constraint.eigenvalue: -0.280506
  constraint.phase_velocity: -1.21275
  constraint.torque_q31: -0.964774
  constraint.torque_q32: -0.979047
  constraint.torque_q41: -0.989985
  constraint.torque_q42: -0.991293
  constraint.normal_force: -0.5764
  constraint.friction+: -0.116358
  constraint.friction-: -0.589564
  constraint.clearance: -0.0293653
  constraint.clearance_mid: -0.562425
  constraint.swing_descent: -3.55088
  constraint.impact_friction+: -0.893389
  constraint.impact_friction-: -0.240967
  constraint.liftoff: -0.274041
