format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17173356068904053
  theta_minus: 0.20718489021724329
bezier:
  degree: 5
  coefficients:
    q31: [-0.29168483553157581, -0.097594889897076376, -0.034359035834556899, 0.10455883906677502, 0.10926602017083273, 0.16496179973475053]
    q32: [0.16496179973475053, 0.18155200218116979, -0.028175372765727239, -0.67811206655164635, -0.55507819010446036, -0.29168483553157581]
    q41: [0.25213520693882968, 0.045162544773412916, 1.2357024015159149e-21, 2.4969152955040827e-20, 1.3509087844260339e-16, 0.096678838218744609]
    q42: [0.096678838218744609, 0.2244455332048203, 0.80089476760247802, 1.8, 0.9458037767266938, 0.25213520693882968]
properties:
  dtheta_plus: 0.82430931151421061
  step_length: 0.30000000000000004
  step_duration: 0.73196339068198069
  speed: 0.40985656361923484
  max_abs_torque: 11.393712334121869
  min_normal_force_mg: 0.70652624837681433
  max_friction_ratio: 0.28585030715768361
  swing_clearance_mid: 0.114307968130899
  cost_of_transport: 0.099599892423150801
  torque_cost: 77.152261189445639
  zero_dynamics_eigenvalue: 0.74974772864004069
  impact_friction_ratio: 0.41003237651375923
  liftoff_velocity: 0.36702677199175182
provenance:
  command: rcbf gait library --out gaits/library (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: d53ae2a-dirty
  date: 2026-12-13T12:38:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 77.152
  max_constraint_violation: 2.24605e-06
  feasible: true
  evaluations: 549
  seconds: 0.215437
  nlopt_status: 3
  settings.step_length: 0.3
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.02
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -2.24605e-06
  constraint.eigenvalue: -0.150252
  constraint.phase_velocity: -2.4322
  constraint.torque_q31: -0.99423
  constraint.torque_q32: -0.998346
  constraint.torque_q41: -0.99848
  constraint.torque_q42: -0.99881
  constraint.normal_force: -0.506524
  constraint.friction+: -0.259399
  constraint.friction-: -0.344534
  constraint.clearance: -0.074339
  constraint.clearance_mid: -1.28616
  constraint.swing_descent: -7.84378
  constraint.impact_friction+: -0.934524
  constraint.impact_friction-: -0.175766
  constraint.liftoff: -0.367487
