format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40467160535431956
  theta_minus: 0.43887840644520076
bezier:
  degree: 5
  coefficients:
    q31: [-1.0480753307743003, -1.3547250642106627, -0.53271510114175613, 0.23538110131562504, -0.26116165301701166, -0.047566300930949268]
    q32: [-0.047566300930949268, -0.25713396789726212, 0.005604987338451343, -0.18466642606246589, -1.4959151636029187, -1.0480753307743003]
    q41: [0.3515360580181553, 0.69267235465795629, 1.6940658945086007e-21, 0, 0.076388691053201813, 0.037618021930493892]
    q42: [0.037618021930493892, 0.13745288637703146, 0.37050657445545526, 1.2799138267633967, 1.5558638382318144, 0.3515360580181553]
properties:
  dtheta_plus: 0.90436021501689934
  step_length: 0.6499999999999998
  step_duration: 1.1546236480744545
  speed: 0.56295399897966181
  max_abs_torque: 86.17251724380337
  min_normal_force_mg: 0.36224001994818211
  max_friction_ratio: 0.50000000222686458
  swing_clearance_mid: 0.10813870402972475
  cost_of_transport: 0.23839079135290703
  torque_cost: 1391.8244231498345
  zero_dynamics_eigenvalue: 0.41457642287902463
  impact_friction_ratio: 0.48568403352144224
  liftoff_velocity: 0.43096387340663356
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1391.82
  max_constraint_violation: 1.3816e-06
  feasible: true
  evaluations: 2244
  seconds: 0.599277
  nlopt_status: 3
  settings.step_length: 0.65
  settings.speed: free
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
  constraint.periodicity: -1.3816e-06
  constraint.eigenvalue: -0.485424
  constraint.phase_velocity: -4.58544
  constraint.torque_q31: -0.855352
  constraint.torque_q32: -0.669968
  constraint.torque_q41: -0.994265
  constraint.torque_q42: -0.988067
  constraint.normal_force: -0.162239
  constraint.friction+: -3.24513e-09
  constraint.friction-: -0.362239
  constraint.torso: -0.0476866
  constraint.clearance: -0.140205
  constraint.clearance_mid: -1.16277
  constraint.swing_descent: -3.6674
  constraint.impact_friction+: -0.886641
  constraint.impact_friction-: -0.0128775
  constraint.liftoff: -0.229834
