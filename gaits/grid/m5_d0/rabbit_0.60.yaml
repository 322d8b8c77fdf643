format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36806217525084239
  theta_minus: 0.40705197859789671
bezier:
  degree: 5
  coefficients:
    q31: [-1.1462373224587397, -1.3174686551530619, -0.582140554816163, 0.0058118993323790571, -0.32814939999868387, -0.20187253932364047]
    q32: [-0.20187253932364047, -0.34331441400546592, -0.21330733821931244, -0.84047946746534008, -1.5, -1.1462373224587397]
    q41: [0.3563502944157943, 0.60453174725152992, 8.3674488838567206e-21, 0, 8.0153284368505536e-21, 0.017849035843074391]
    q42: [0.017849035843074391, 0.16084019062129457, 1.0801767283831192, 1.8, 1.3951603202845324, 0.3563502944157943]
properties:
  dtheta_plus: 1.0270783891501429
  step_length: 0.60000000000000009
  step_duration: 1.0566990528333449
  speed: 0.56780594095472126
  max_abs_torque: 42.591575607765286
  min_normal_force_mg: 0.59569268480916182
  max_friction_ratio: 0.59999999079661881
  swing_clearance_mid: 0.17229021608780304
  cost_of_transport: 0.18453730318851136
  torque_cost: 763.78884318393511
  zero_dynamics_eigenvalue: 0.44293012791354058
  impact_friction_ratio: 0.44452329140404739
  liftoff_velocity: 0.46273688518289957
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0 m) (step 0.6 m, degree 5, started from the neighbouring load's rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 763.787
  max_constraint_violation: 1.14424e-06
  feasible: true
  evaluations: 2772
  seconds: 1.28986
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
  constraint.periodicity: -1.14424e-06
  constraint.eigenvalue: -0.45707
  constraint.phase_velocity: -4.11552
  constraint.torque_q31: -0.920477
  constraint.torque_q32: -0.9336
  constraint.torque_q41: -0.989778
  constraint.torque_q42: -0.996489
  constraint.normal_force: -0.395692
  constraint.friction+: 9.72934e-08
  constraint.friction-: -0.443196
  constraint.clearance: -0.12496
  constraint.clearance_mid: -2.4458
  constraint.swing_descent: -3.93856
  constraint.impact_friction+: -0.95447
  constraint.impact_friction-: -0.142072
  constraint.liftoff: -0.270912
