format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.17311943964261153
  theta_minus: 0.20216607236577638
bezier:
  degree: 5
  coefficients:
    q31: [-0.31676212534413734, -0.069816656929326509, 0.028265731559214649, 0.0070412468220341839, 0.079862551277226648, 0.12043593243162902]
    q32: [0.12043593243162902, 0.063129490033101393, -0.32908230831841573, -0.95633044327458561, -0.78028550968616794, -0.31676212534413734]
    q41: [0.25219986515320392, -0.026995106418757298, 0, 2.7080471168401463e-16, 0, 0.13878625973719194]
    q42: [0.13878625973719194, 0.39078434483013264, 1.8, 1.8, 1.3174462678345573, 0.25219986515320392]
properties:
  dtheta_plus: 0.90278596141687018
  step_length: 0.245
  step_duration: 0.64578243446527051
  speed: 0.37938473845741594
  max_abs_torque: 13.844363668929899
  min_normal_force_mg: 0.66376290023287776
  max_friction_ratio: 0.3030141387694073
  swing_clearance_mid: 0.17184896171949343
  cost_of_transport: 0.14706599971421219
  torque_cost: 62.593286333737147
  zero_dynamics_eigenvalue: 0.70759981822169138
  impact_friction_ratio: 0.21469866378579064
  liftoff_velocity: 0.40204211925885591
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.33 m) (step 0.245 m, degree 5, started from the neighbouring load's rabbit_0.24.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 62.5927
  max_constraint_violation: 4.6456e-06
  feasible: true
  evaluations: 574
  seconds: 0.182635
  nlopt_status: 3
  settings.step_length: 0.245
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.041
  settings.clearance_floor: 0.049
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -4.6456e-06
  constraint.eigenvalue: -0.1924
  constraint.phase_velocity: -3.1238
  constraint.torque_q31: -0.997688
  constraint.torque_q32: -0.998216
  constraint.torque_q41: -0.999156
  constraint.torque_q42: -0.991481
  constraint.normal_force: -0.463757
  constraint.friction+: -0.233209
  constraint.friction-: -0.355494
  constraint.clearance: -4.14002e-07
  constraint.clearance_mid: -3.19144
  constraint.swing_descent: -5.20668
  constraint.impact_friction+: -0.796547
  constraint.impact_friction-: -0.376717
  constraint.liftoff: -0.319341
