format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36800844252951526
  theta_minus: 0.40712182690108339
bezier:
  degree: 5
  coefficients:
    q31: [-1.1464419813271893, -1.3907497169389129, -0.60526775316221748, 0.1995055116165747, -0.29191136581752097, -0.20131076106713824]
    q32: [-0.20131076106713824, -0.38023746078119974, -0.030758344188309646, -0.66296459077009473, -1.5, -1.1464419813271893]
    q41: [0.35686707759534864, 0.65975733558413308, 0, 0, 4.8228176830167644e-16, 0.016865175936443814]
    q42: [0.016865175936443814, 0.14903829538561095, 0.2415616741325475, 1.8, 1.440812586732843, 0.35686707759534864]
properties:
  dtheta_plus: 0.99752166254536923
  step_length: 0.59999999999999998
  step_duration: 1.146766156688934
  speed: 0.52321041783477829
  max_abs_torque: 49.638964635601326
  min_normal_force_mg: 0.70859875415068296
  max_friction_ratio: 0.5999999868966529
  swing_clearance_mid: 0.10800585798866247
  cost_of_transport: 0.19332364154686776
  torque_cost: 980.81257334001407
  zero_dynamics_eigenvalue: 0.44846678462901368
  impact_friction_ratio: 0.41025403023288759
  liftoff_velocity: 0.43132574046074301
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0 m) (step 0.6 m, degree 5, started from the neighbouring load's rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 980.808
  max_constraint_violation: 2.24604e-06
  feasible: true
  evaluations: 512
  seconds: 0.222621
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
  constraint.periodicity: -2.24604e-06
  constraint.eigenvalue: -0.451533
  constraint.phase_velocity: -2.82296
  constraint.torque_q31: -0.890487
  constraint.torque_q32: -0.924514
  constraint.torque_q41: -0.986889
  constraint.torque_q42: -0.997261
  constraint.normal_force: -0.508598
  constraint.friction+: 2.66409e-07
  constraint.friction-: -0.512111
  constraint.clearance: -0.09118
  constraint.clearance_mid: -1.16012
  constraint.swing_descent: -4.38326
  constraint.impact_friction+: -0.934656
  constraint.impact_friction-: -0.175547
  constraint.liftoff: -0.26689
