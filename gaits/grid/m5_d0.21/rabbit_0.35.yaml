format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20208575683570246
  theta_minus: 0.24139459460104906
bezier:
  degree: 5
  coefficients:
    q31: [-0.37678346421240422, -0.15708879850142496, -0.061459011753434108, 0.082050667255371398, 0.075996473015716853, 0.16016709037374646]
    q32: [0.16016709037374646, 0.17399408877528894, -0.17926805589791617, -0.75233254209910783, -0.74138109515599993, -0.37678346421240422]
    q41: [0.28241587204886015, 0.046752317346160588, 3.1761057859452591e-16, 7.1562615888195425e-17, 1.1885021867460243e-16, 0.0954754657500618]
    q42: [0.0954754657500618, 0.24121037894654984, 1.3555896286467812, 1.7999999999999998, 1.1841861151596336, 0.28241587204886015]
properties:
  dtheta_plus: 0.89048933893377935
  step_length: 0.34999999999999992
  step_duration: 0.79988547084400785
  speed: 0.43756264210011669
  max_abs_torque: 14.520211901665316
  min_normal_force_mg: 0.77511935511570007
  max_friction_ratio: 0.33300775948336714
  swing_clearance_mid: 0.16411616101743476
  cost_of_transport: 0.14319459233334172
  torque_cost: 122.88156380426409
  zero_dynamics_eigenvalue: 0.68942628315680132
  impact_friction_ratio: 0.3539407763808386
  liftoff_velocity: 0.44018423057229361
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.21 m) (step 0.35 m, degree 5, started from the neighbouring load's rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 122.88
  max_constraint_violation: 5.78941e-06
  feasible: true
  evaluations: 553
  seconds: 0.25291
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
  constraint.periodicity: -5.78941e-06
  constraint.eigenvalue: -0.210574
  constraint.phase_velocity: -2.70366
  constraint.torque_q31: -0.990974
  constraint.torque_q32: -0.995096
  constraint.torque_q41: -0.997473
  constraint.torque_q42: -0.990629
  constraint.normal_force: -0.575114
  constraint.friction+: -0.228475
  constraint.friction-: -0.369573
  constraint.clearance: -1.19319e-08
  constraint.clearance_mid: -2.28232
  constraint.swing_descent: -4.39582
  constraint.impact_friction+: -0.899274
  constraint.impact_friction-: -0.231959
  constraint.liftoff: -0.379711
