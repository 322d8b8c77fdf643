format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27102054987112595
  theta_minus: 0.30184800704187997
bezier:
  degree: 5
  coefficients:
    q31: [-0.68338841820669249, -0.52117051799986092, -0.27165636292780898, 0.0040351236941571396, -0.12558735843269067, 0.0082153090908266835]
    q32: [0.0082153090908266835, 0.03371758040944365, 0.20594517235120727, -0.85877776152346896, -1.1263672442801909, -0.68338841820669249]
    q41: [0.27121220059472256, 0.13320609542979056, 3.5076904895221458e-17, 5.2274108944207111e-18, 9.8214740783557006e-17, 0.033741859825696052]
    q42: [0.033741859825696052, 0.12725265473583014, 0.17344565332859999, 1.8, 1.3706038823230222, 0.27121220059472256]
properties:
  dtheta_plus: 0.99816686170663682
  step_length: 0.44999999999999996
  step_duration: 0.9306948524373001
  speed: 0.48350971193355341
  max_abs_torque: 26.950895189761347
  min_normal_force_mg: 1.0923654707507782
  max_friction_ratio: 0.39984751625773002
  swing_clearance_mid: 0.093583423494621731
  cost_of_transport: 0.17172828662838502
  torque_cost: 294.30065128271821
  zero_dynamics_eigenvalue: 0.62206408335317165
  impact_friction_ratio: 0.35409950575416205
  liftoff_velocity: 0.47365100941190053
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0 m) (step 0.45 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 294.299
  max_constraint_violation: 2.00169e-06
  feasible: true
  evaluations: 553
  seconds: 0.292878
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
  constraint.periodicity: -2.00169e-06
  constraint.eigenvalue: -0.277936
  constraint.phase_velocity: -2.85489
  constraint.torque_q31: -0.967718
  constraint.torque_q32: -0.973703
  constraint.torque_q41: -0.992659
  constraint.torque_q42: -0.990388
  constraint.normal_force: -0.892365
  constraint.friction+: -0.218639
  constraint.friction-: -0.488816
  constraint.clearance: -0.0319865
  constraint.clearance_mid: -0.871668
  constraint.swing_descent: -3.75125
  constraint.impact_friction+: -0.899379
  constraint.impact_friction-: -0.231797
  constraint.liftoff: -0.354831
