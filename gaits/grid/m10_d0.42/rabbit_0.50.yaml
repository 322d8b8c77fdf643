format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30432332285866692
  theta_minus: 0.33464029037632009
bezier:
  degree: 5
  coefficients:
    q31: [-0.60240954087803167, -0.51456660253812825, -0.12170995266089032, 0.045529233580737613, -0.014146577592231663, 0.16227496004276479]
    q32: [0.16227496004276479, 0.15583939213500839, 0.53128345240958497, -0.82875423618493504, -1.012377970632325, -0.60240954087803167]
    q41: [0.28473547408587635, 0.28665999451675334, 9.1982708745728772e-17, 0, 1.5711633729026441e-20, 0.03329369871425749]
    q42: [0.03329369871425749, 0.18443097773796052, 3.407806737337242e-18, 1.8, 1.203426251144724, 0.28473547408587635]
properties:
  dtheta_plus: 0.9375613919576592
  step_length: 0.49999999999999989
  step_duration: 1.05390318399239
  speed: 0.47442688056591947
  max_abs_torque: 34.003413091972646
  min_normal_force_mg: 0.58510664299932347
  max_friction_ratio: 0.57443073690608681
  swing_clearance_mid: 0.0863168247957663
  cost_of_transport: 0.16853263563584372
  torque_cost: 474.65150170976165
  zero_dynamics_eigenvalue: 0.57123026522772402
  impact_friction_ratio: 0.39093279371724698
  liftoff_velocity: 0.43707419534469538
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.42 m) (step 0.5 m, degree 5, started from the neighbouring load's rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 474.648
  max_constraint_violation: 4.60635e-06
  feasible: true
  evaluations: 565
  seconds: 0.262213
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
  constraint.periodicity: -4.60635e-06
  constraint.eigenvalue: -0.32877
  constraint.phase_velocity: -2.22671
  constraint.torque_q31: -0.948611
  constraint.torque_q32: -0.959486
  constraint.torque_q41: -0.984404
  constraint.torque_q42: -0.99243
  constraint.normal_force: -0.385103
  constraint.friction+: -0.0149591
  constraint.friction-: -0.498682
  constraint.clearance: -0.0602648
  constraint.clearance_mid: -0.726336
  constraint.swing_descent: -3.4071
  constraint.impact_friction+: -0.922915
  constraint.impact_friction-: -0.194717
  constraint.liftoff: -0.274309
