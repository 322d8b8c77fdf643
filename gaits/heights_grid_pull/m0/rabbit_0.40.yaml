format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24886851418747719
  theta_minus: 0.25763587164558838
bezier:
  degree: 5
  coefficients:
    q31: [-0.41016299583253918, -0.35692932499896718, -0.2629852589776282, 0.34572625494629189, 0.084557639653750336, 0.13159460023073249]
    q32: [0.13159460023073249, 0.10581316325472592, -0.49081066581175159, -0.52954177266739411, -0.58027356564008914, -0.41016299583253918]
    q41: [0.1637933429282753, 0.16930411005037344, 0, 0, 0, 0.093286922467863048]
    q42: [0.093286922467863048, 0.23369672234376676, 1.8, 1.0216397298763702, 0.3146540831518852, 0.1637933429282753]
properties:
  dtheta_plus: 0.83722314637297868
  step_length: 0.40000000000000002
  step_duration: 1.1074021031675265
  speed: 0.36120574347463424
  max_abs_torque: 30.335287864289686
  min_normal_force_mg: 0.67743918519302937
  max_friction_ratio: 0.4565635930125464
  swing_clearance_mid: 0.096588747914356454
  cost_of_transport: 0.093951664689777906
  torque_cost: 378.66054443489139
  zero_dynamics_eigenvalue: 0.70171318256801218
  impact_friction_ratio: 0.16481768357589341
  liftoff_velocity: 0.3349108225626144
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 378.66
  max_constraint_violation: 3.04147e-06
  feasible: true
  evaluations: 546
  seconds: 0.130161
  nlopt_status: 3
  settings.step_length: 0.4
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -1.44832e-06
  constraint.eigenvalue: -0.198287
  constraint.phase_velocity: -0.849493
  constraint.torque_q31: -0.959101
  constraint.torque_q32: -0.991633
  constraint.torque_q41: -0.989548
  constraint.torque_q42: -0.99383
  constraint.normal_force: -0.477438
  constraint.friction+: -0.0294248
  constraint.friction-: -0.259502
  constraint.torso: -0.820726
  constraint.contact_pull: 3.04147e-06
  constraint.reach: -0.4
  constraint.clearance: -1.43532e-09
  constraint.clearance_mid: -0.931775
  constraint.swing_descent: -3.65776
  constraint.touchdown_forward: -3.91269e-09
  constraint.impact_friction+: -0.655968
  constraint.impact_friction-: -0.33072
  constraint.liftoff: -0.312849
  constraint.speed_min: -0.20404
