format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20354253110203258
  theta_minus: 0.23965502181989934
bezier:
  degree: 5
  coefficients:
    q31: [-0.35903090031192064, -0.12286628289313226, 0.0035878214269187592, 0.0044302508191844938, 0.066573010835391105, 0.17691060819251858]
    q32: [0.17691060819251858, 0.20156449741246818, -0.082588198556360917, -0.8804022663717147, -0.77041009132424354, -0.35903090031192064]
    q41: [0.26764294236560715, 0.023358539739113199, 2.6626111197650954e-20, 8.3570207034903855e-20, 1.7540818994209014e-19, 0.08215503120059249]
    q42: [0.08215503120059249, 0.23272321821482062, 1.3780481940471816, 1.8, 1.2058355429798124, 0.26764294236560715]
properties:
  dtheta_plus: 0.88235879627603431
  step_length: 0.34999999999999998
  step_duration: 0.87359005662813582
  speed: 0.40064558581507037
  max_abs_torque: 20.863683612007911
  min_normal_force_mg: 0.98901426532144043
  max_friction_ratio: 0.32350803891212837
  swing_clearance_mid: 0.16515848342062517
  cost_of_transport: 0.18580100304755173
  torque_cost: 185.78322433428107
  zero_dynamics_eigenvalue: 0.6990362025659459
  impact_friction_ratio: 0.30904016649965604
  liftoff_velocity: 0.43324029633375022
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.42 m) (step 0.35 m, degree 5, started from the neighbouring load's rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 185.782
  max_constraint_violation: 4.57273e-06
  feasible: true
  evaluations: 553
  seconds: 0.264113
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
  constraint.periodicity: -4.57273e-06
  constraint.eigenvalue: -0.200964
  constraint.phase_velocity: -1.60829
  constraint.torque_q31: -0.989917
  constraint.torque_q32: -0.994494
  constraint.torque_q41: -0.996939
  constraint.torque_q42: -0.980653
  constraint.normal_force: -0.789009
  constraint.friction+: -0.279344
  constraint.friction-: -0.470944
  constraint.clearance: -3.94519e-07
  constraint.clearance_mid: -2.30317
  constraint.swing_descent: -4.3988
  constraint.impact_friction+: -0.868512
  constraint.impact_friction-: -0.277988
  constraint.liftoff: -0.344511
