format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3371728512542263
  theta_minus: 0.36889814760533118
bezier:
  degree: 5
  coefficients:
    q31: [-1.0332452465538116, -1.0229214743179214, -0.51820252920142595, -0.044407894788950589, -0.34065676279082946, -0.18753010974414819]
    q32: [-0.18753010974414819, -0.23312390126546106, 0.17486130787595422, -0.91674058403894076, -1.4647779447040952, -1.0332452465538116]
    q41: [0.306422379066012, 0.37397400091502619, 0, 2.5685850609013031e-17, 5.2492325807243501e-17, 0.027134103165800234]
    q42: [0.027134103165800234, 0.15504270063209991, 1.7511506211976202e-17, 1.8, 1.3841206259424221, 0.306422379066012]
properties:
  dtheta_plus: 1.0666920007546588
  step_length: 0.55000000000000016
  step_duration: 1.0109611390474298
  speed: 0.54403673767147309
  max_abs_torque: 43.567072307992191
  min_normal_force_mg: 0.76887501863089724
  max_friction_ratio: 0.59998447190741999
  swing_clearance_mid: 0.093273730813855538
  cost_of_transport: 0.18234092823943845
  torque_cost: 602.21975797129517
  zero_dynamics_eigenvalue: 0.50164709230815629
  impact_friction_ratio: 0.40078416855728305
  liftoff_velocity: 0.50609486382848556
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0 m) (step 0.55 m, degree 5, started from the neighbouring load's rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 602.217
  max_constraint_violation: 2.78503e-06
  feasible: true
  evaluations: 495
  seconds: 0.263347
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
  constraint.periodicity: -2.78503e-06
  constraint.eigenvalue: -0.398353
  constraint.phase_velocity: -3.63757
  constraint.torque_q31: -0.91564
  constraint.torque_q32: -0.928238
  constraint.torque_q41: -0.978633
  constraint.torque_q42: -0.994199
  constraint.normal_force: -0.568874
  constraint.friction+: -1.14264e-05
  constraint.friction-: -0.465266
  constraint.clearance: -0.090731
  constraint.clearance_mid: -0.865475
  constraint.swing_descent: -3.83095
  constraint.impact_friction+: -0.928953
  constraint.impact_friction-: -0.184917
  constraint.liftoff: -0.311045
