format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3376969086960655
  theta_minus: 0.36821359312419444
bezier:
  degree: 5
  coefficients:
    q31: [-0.65316966319068315, -0.63555236146106098, -0.081488533309170066, -0.034514074261887066, 0.0016794908125475851, 0.1897516663629078]
    q32: [0.1897516663629078, 0.17021661422908138, 0.73773887217128908, -0.95652968845138853, -1.0637970605583336, -0.65316966319068315]
    q41: [0.30050209053756705, 0.44489459778576945, 1.0168672883435238e-16, 6.1012418465437694e-17, 1.0245964639872193e-16, 0.026480435070904973]
    q42: [0.026480435070904973, 0.20734920779191884, 5.5417077634553396e-17, 1.8, 1.242440005507327, 0.30050209053756705]
properties:
  dtheta_plus: 0.92113155181283579
  step_length: 0.55000000000000016
  step_duration: 1.117486975046424
  speed: 0.4921757588961172
  max_abs_torque: 41.551586832064963
  min_normal_force_mg: 0.52344796612559374
  max_friction_ratio: 0.5999520481358992
  swing_clearance_mid: 0.095726957595077378
  cost_of_transport: 0.18937159329861031
  torque_cost: 760.12966884861578
  zero_dynamics_eigenvalue: 0.52514900988173152
  impact_friction_ratio: 0.41580490030259654
  liftoff_velocity: 0.42370002078352698
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.63 m) (step 0.55 m, degree 5, started from the neighbouring load's rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:57:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 760.123
  max_constraint_violation: 6.17012e-06
  feasible: true
  evaluations: 477
  seconds: 0.227695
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
  constraint.periodicity: -6.17012e-06
  constraint.eigenvalue: -0.374851
  constraint.phase_velocity: -2.13777
  constraint.torque_q31: -0.924166
  constraint.torque_q32: -0.963516
  constraint.torque_q41: -0.987834
  constraint.torque_q42: -0.993464
  constraint.normal_force: -0.323444
  constraint.friction+: -2.34223e-05
  constraint.friction-: -0.526201
  constraint.clearance: -0.0948052
  constraint.clearance_mid: -0.914539
  constraint.swing_descent: -3.42147
  constraint.impact_friction+: -0.937953
  constraint.impact_friction-: -0.170078
  constraint.liftoff: -0.242159
