format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3397619324030321
  theta_minus: 0.3655194905893196
bezier:
  degree: 5
  coefficients:
    q31: [-1.0777932722923835, -1.087451857824556, -0.54498119295241398, -0.04697526297011622, -0.39653056407206588, -0.24686877068252638]
    q32: [-0.24686877068252638, -0.29138536184198499, 0.16569417210068799, -0.93327995028675936, -1.5, -1.0777932722923835]
    q41: [0.27606267977870302, 0.37422739730149585, 0, 1.1576053632026052e-17, 6.460310362541198e-18, 0.024776522543692048]
    q42: [0.024776522543692048, 0.14326825701098517, 2.1970693585208449e-18, 1.8, 1.310168035023453, 0.27606267977870302]
properties:
  dtheta_plus: 1.0681054265923937
  step_length: 0.54999999999999993
  step_duration: 1.0510741126408272
  speed: 0.52327423288746322
  max_abs_torque: 51.069183655792799
  min_normal_force_mg: 0.91923048527696583
  max_friction_ratio: 0.59406818433046282
  swing_clearance_mid: 0.090266857781554244
  cost_of_transport: 0.17849514245843642
  torque_cost: 707.93005946125379
  zero_dynamics_eigenvalue: 0.51537286023093598
  impact_friction_ratio: 0.38735282035161045
  liftoff_velocity: 0.49957278234533725
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0 m) (step 0.55 m, degree 5, started from the neighbouring load's rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 707.926
  max_constraint_violation: 2.43684e-06
  feasible: true
  evaluations: 447
  seconds: 0.231501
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
  constraint.periodicity: -2.43684e-06
  constraint.eigenvalue: -0.384627
  constraint.phase_velocity: -2.98356
  constraint.torque_q31: -0.884086
  constraint.torque_q32: -0.92485
  constraint.torque_q41: -0.971733
  constraint.torque_q42: -0.997683
  constraint.normal_force: -0.71923
  constraint.friction+: -0.00545216
  constraint.friction-: -0.514422
  constraint.clearance: -0.0874578
  constraint.clearance_mid: -0.805337
  constraint.swing_descent: -3.50294
  constraint.impact_friction+: -0.920694
  constraint.impact_friction-: -0.198291
  constraint.liftoff: -0.313868
