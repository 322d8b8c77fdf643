format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2951601966953511
  theta_minus: 0.34597409436900944
bezier:
  degree: 5
  coefficients:
    q31: [-0.74151532741402737, -0.66412092446892601, -0.33467947391579639, 0.12624369426479301, -0.06086441304291617, 0.062947668652713951]
    q32: [0.062947668652713951, 0.016981812724066014, -0.23396646480994568, -0.71151911028297765, -1.134136241985231, -0.74151532741402737]
    q41: [0.36877956592198929, 0.31328664666105921, 5.2939559203393771e-22, 3.705769144237564e-22, 3.1763735522036263e-22, 0.042122155917227781]
    q42: [0.042122155917227781, 0.18327118923369348, 1.3330418485420308, 1.7986261865412878, 1.4312180546122435, 0.36877956592198929]
properties:
  dtheta_plus: 0.99316536964715019
  step_length: 0.49999999999999994
  step_duration: 0.93610471333353529
  speed: 0.53412827953772868
  max_abs_torque: 25.880533950319069
  min_normal_force_mg: 0.53199191011815039
  max_friction_ratio: 0.53994281294274493
  swing_clearance_mid: 0.18312410211129215
  cost_of_transport: 0.16422745769138508
  torque_cost: 307.98013966368489
  zero_dynamics_eigenvalue: 0.52449645402508771
  impact_friction_ratio: 0.41891291165409639
  liftoff_velocity: 0.48280308183555365
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --out gaits/library (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: c1e80fb-dirty
  date: 2026-12-13T13:41:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 307.979
  max_constraint_violation: 1.74515e-06
  feasible: true
  evaluations: 3485
  seconds: 0.907289
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -1.74515e-06
  constraint.eigenvalue: -0.375504
  constraint.phase_velocity: -4.25981
  constraint.torque_q31: -0.970897
  constraint.torque_q32: -0.970231
  constraint.torque_q41: -0.991301
  constraint.torque_q42: -0.98348
  constraint.normal_force: -0.331991
  constraint.friction+: -0.0319497
  constraint.friction-: -0.374954
  constraint.clearance: -0.0866741
  constraint.clearance_mid: -2.66248
  constraint.swing_descent: -4.7824
  constraint.impact_friction+: -0.939784
  constraint.impact_friction-: -0.167024
  constraint.liftoff: -0.317393
