format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17275038861003292
  theta_minus: 0.20670809271109514
bezier:
  degree: 5
  coefficients:
    q31: [-0.31395615319205583, -0.072071745585727209, 0.015864201658210331, -0.0015493469665287215, 0.071307561177966466, 0.12764373589086353]
    q32: [0.12764373589086353, 0.10751607584141429, -0.3276563164450545, -0.88468970239119904, -0.71094961312824856, -0.31395615319205583]
    q41: [0.27121193255326775, -0.0093462521255060493, 4.0172368640824237e-16, 3.1471691881522758e-16, 0, 0.14692911702968522]
    q42: [0.14692911702968522, 0.36575645488267827, 1.8, 1.7999999999999996, 1.1943810342295673, 0.27121193255326775]
properties:
  dtheta_plus: 0.80564945918706132
  step_length: 0.29999999999999993
  step_duration: 0.7884881217128048
  speed: 0.38047497703366867
  max_abs_torque: 21.0508308968056
  min_normal_force_mg: 0.84484378076625299
  max_friction_ratio: 0.30651363761416783
  swing_clearance_mid: 0.19882740195529031
  cost_of_transport: 0.20287640044246039
  torque_cost: 152.65790973863375
  zero_dynamics_eigenvalue: 0.71039729764427473
  impact_friction_ratio: 0.27354130657984049
  liftoff_velocity: 0.44569117059301855
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.42 m) (step 0.3 m, degree 5, started from the neighbouring load's rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 152.657
  max_constraint_violation: 4.78493e-06
  feasible: true
  evaluations: 505
  seconds: 0.188152
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -4.78493e-06
  constraint.eigenvalue: -0.189603
  constraint.phase_velocity: -1.57485
  constraint.torque_q31: -0.994858
  constraint.torque_q32: -0.99649
  constraint.torque_q41: -0.997962
  constraint.torque_q42: -0.980305
  constraint.normal_force: -0.644835
  constraint.friction+: -0.280245
  constraint.friction-: -0.449552
  constraint.clearance: -4.0634e-07
  constraint.clearance_mid: -2.97655
  constraint.swing_descent: -5.5464
  constraint.impact_friction+: -0.842587
  constraint.impact_friction-: -0.31489
  constraint.liftoff: -0.39557
