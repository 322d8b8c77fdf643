format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19535030819942478
  theta_minus: 0.18469917192484459
bezier:
  degree: 5
  coefficients:
    q31: [-0.37782187454413907, -0.27435874480518635, -0.12131540643229839, 0.16747294622104072, 0.024105430208359469, -0.014632233428109265]
    q32: [-0.014632233428109265, -0.11985385919528792, -0.47463053123720961, -0.5430078119081051, -0.60110540441350147, -0.37782187454413907]
    q41: [0.22497809862311688, 0.15179777919181991, 1.8211324832997705e-16, 0, 6.5948947657859438e-16, 0.25869777663959598]
    q42: [0.25869777663959598, 0.58592283625779784, 1.5028678548936736, 0.70278224308082904, 0.49067049307335597, 0.22497809862311688]
properties:
  dtheta_plus: 0.66299437576585318
  step_length: 0.30000000000000004
  step_duration: 0.97587990402735292
  speed: 0.30741487632026426
  max_abs_torque: 19.756580434706695
  min_normal_force_mg: 0.36079729173201802
  max_friction_ratio: 0.59999989480890004
  swing_clearance_mid: 0.074791666448310534
  cost_of_transport: 0.11586731485561849
  torque_cost: 325.1569524371975
  zero_dynamics_eigenvalue: 0.6558316280748544
  impact_friction_ratio: 0.090761435210493846
  liftoff_velocity: 0.36099437324009753
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --touchdown-forward 0 --out gaits/touchdown (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 2431fc5
  date: 2026-12-22T10:09:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 325.156
  max_constraint_violation: 2.09949e-06
  feasible: true
  evaluations: 588
  seconds: 0.0914132
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -2.09949e-06
  constraint.eigenvalue: -0.244168
  constraint.phase_velocity: -0.555106
  constraint.torque_q31: -0.982652
  constraint.torque_q32: -0.985057
  constraint.torque_q41: -0.986927
  constraint.torque_q42: -0.998782
  constraint.normal_force: -0.160795
  constraint.friction+: 1.45256e-06
  constraint.friction-: -0.432956
  constraint.clearance: 3.28754e-09
  constraint.clearance_mid: -0.495833
  constraint.swing_descent: -5.26229
  constraint.touchdown_forward: -2.67025e-08
  constraint.impact_friction+: -0.687934
  constraint.impact_friction-: -0.507154
  constraint.liftoff: -0.41036
