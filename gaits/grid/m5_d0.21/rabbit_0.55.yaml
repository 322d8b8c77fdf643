format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33651264390929903
  theta_minus: 0.36975713838610785
bezier:
  degree: 5
  coefficients:
    q31: [-0.8277137937314627, -0.85438639266274075, -0.36986535491391376, 0.11888176939712494, -0.13608395805014353, 0.021681895295327325]
    q32: [0.021681895295327325, -0.053363056226526775, 0.30630785098806296, -0.70575656891587613, -1.2004623996866446, -0.8277137937314627]
    q41: [0.31366061267756273, 0.41128485784420155, 0, 6.1885180038464844e-17, 0, 0.027408799214796432]
    q42: [0.027408799214796432, 0.17557944012297255, 7.3038942975133973e-16, 1.8, 1.2598370078705756, 0.31366061267756273]
properties:
  dtheta_plus: 0.97960126269387582
  step_length: 0.54999999999999993
  step_duration: 1.0333884498844832
  speed: 0.53222967613145034
  max_abs_torque: 35.883735859609146
  min_normal_force_mg: 0.55497005379467146
  max_friction_ratio: 0.59997641077612551
  swing_clearance_mid: 0.092937536972431789
  cost_of_transport: 0.15594994221663769
  torque_cost: 510.90051239199215
  zero_dynamics_eigenvalue: 0.51288174193331915
  impact_friction_ratio: 0.4329031123709981
  liftoff_velocity: 0.45779823369870287
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.21 m) (step 0.55 m, degree 5, started from the neighbouring load's rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 510.898
  max_constraint_violation: 3.59584e-06
  feasible: true
  evaluations: 596
  seconds: 0.355434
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
  constraint.periodicity: -3.59584e-06
  constraint.eigenvalue: -0.387118
  constraint.phase_velocity: -3.62513
  constraint.torque_q31: -0.953903
  constraint.torque_q32: -0.942771
  constraint.torque_q41: -0.98698
  constraint.torque_q42: -0.996083
  constraint.normal_force: -0.354969
  constraint.friction+: -1.24298e-05
  constraint.friction-: -0.419294
  constraint.clearance: -0.0865436
  constraint.clearance_mid: -0.858751
  constraint.swing_descent: -3.43933
  constraint.impact_friction+: -0.947895
  constraint.impact_friction-: -0.153345
  constraint.liftoff: -0.280939
