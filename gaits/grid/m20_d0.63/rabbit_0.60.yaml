format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37512839084403526
  theta_minus: 0.39729662651089542
bezier:
  degree: 5
  coefficients:
    q31: [-0.67639723191936807, -0.80167443194782373, 0.063513306726290408, -0.12744624653105921, -0.0019898531627012463, 0.22133658158604838]
    q32: [0.22133658158604838, 0.12762925020903976, 1.2890138737506032, -1.1312243112942304, -1.1199571663623049, -0.67639723191936807]
    q41: [0.26875431899018049, 0.63200539214592277, 3.5655343694901426e-19, 0, 4.451734120225482e-19, 0.018136726689208765]
    q42: [0.018136726689208765, 0.29459082712678619, 6.1335224078212511e-16, 1.8, 1.2331248008369962, 0.26875431899018049]
properties:
  dtheta_plus: 0.79267180769372292
  step_length: 0.60000000000000009
  step_duration: 1.2701500100009628
  speed: 0.47238514764058875
  max_abs_torque: 70.758029301698869
  min_normal_force_mg: 0.48686446404206263
  max_friction_ratio: 0.59993105239576339
  swing_clearance_mid: 0.122185081849505
  cost_of_transport: 0.25814331506019705
  torque_cost: 1921.9033856920792
  zero_dynamics_eigenvalue: 0.48534609302470738
  impact_friction_ratio: 0.43357716720651507
  liftoff_velocity: 0.3686240991362526
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.63 m) (step 0.6 m, degree 5, started from the neighbouring load's rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:57:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1921.89
  max_constraint_violation: 8.34935e-06
  feasible: true
  evaluations: 529
  seconds: 0.204808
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
  constraint.periodicity: -8.34935e-06
  constraint.eigenvalue: -0.414654
  constraint.phase_velocity: -1.18872
  constraint.torque_q31: -0.778198
  constraint.torque_q32: -0.947057
  constraint.torque_q41: -0.99002
  constraint.torque_q42: -0.993511
  constraint.normal_force: -0.286858
  constraint.friction+: -3.1359e-05
  constraint.friction-: -0.584198
  constraint.clearance: -0.105404
  constraint.clearance_mid: -1.4437
  constraint.swing_descent: -3.02073
  constraint.impact_friction+: -0.94828
  constraint.impact_friction-: -0.152689
  constraint.liftoff: -0.183245
