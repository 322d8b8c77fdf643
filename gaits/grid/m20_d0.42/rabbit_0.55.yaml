format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34064362267087578
  theta_minus: 0.36436353257750942
bezier:
  degree: 5
  coefficients:
    q31: [-0.64456873700599471, -0.65852900961074456, 0.035386387418918364, -0.044418793004801692, -0.034593461016355763, 0.18131578260287617]
    q32: [0.18131578260287617, 0.10173439659916375, 0.98396590978229226, -0.96101348711117529, -1.1098034229599973, -0.64456873700599471]
    q41: [0.26483362915007841, 0.38468765033164276, 7.2217287929072799e-17, 0, 0, 0.023078900429107107]
    q42: [0.023078900429107107, 0.23824183945101846, 1.2883953462889145e-17, 1.8, 1.261047716131666, 0.26483362915007841]
properties:
  dtheta_plus: 0.83451419968432872
  step_length: 0.54999999999999993
  step_duration: 1.2356266942968763
  speed: 0.44511825662116594
  max_abs_torque: 51.578491784315503
  min_normal_force_mg: 0.54102171280114009
  max_friction_ratio: 0.59995263868283255
  swing_clearance_mid: 0.1058867097459138
  cost_of_transport: 0.22438981087084461
  torque_cost: 1127.6906199546559
  zero_dynamics_eigenvalue: 0.52965231463359497
  impact_friction_ratio: 0.40498016767471862
  liftoff_velocity: 0.39885243091196609
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.42 m) (step 0.55 m, degree 5, started from the neighbouring load's rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1127.68
  max_constraint_violation: 5.88482e-06
  feasible: true
  evaluations: 512
  seconds: 0.251129
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -5.88482e-06
  constraint.eigenvalue: -0.370348
  constraint.phase_velocity: -1.0274
  constraint.torque_q31: -0.882317
  constraint.torque_q32: -0.938634
  constraint.torque_q41: -0.986235
  constraint.torque_q42: -0.989233
  constraint.normal_force: -0.341016
  constraint.friction+: -2.35244e-05
  constraint.friction-: -0.649196
  constraint.clearance: -0.0944052
  constraint.clearance_mid: -1.11773
  constraint.swing_descent: -3.13266
  constraint.impact_friction+: -0.931492
  constraint.impact_friction-: -0.180759
  constraint.liftoff: -0.221109
