format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.32753960749365618
  theta_minus: 0.38138333879043473
bezier:
  degree: 5
  coefficients:
    q31: [-0.89118873030264489, -0.90833000767425887, -0.47382926639869516, 0.18871549291612097, -0.11976570217749824, 0.002964133540843239]
    q32: [0.002964133540843239, -0.11060131626998188, -0.31381412754073773, -0.61307168294946957, -1.2993904184449234, -0.89118873030264489]
    q41: [0.39900980867715835, 0.41436744320827584, 0, 6.792240737001987e-17, 0, 0.028549973558364024]
    q42: [0.028549973558364024, 0.18057718341882861, 1.306058424897186, 1.8, 1.5735364753960135, 0.39900980867715835]
properties:
  dtheta_plus: 0.97330101031786675
  step_length: 0.55000000000000004
  step_duration: 1.0096074153611232
  speed: 0.54476620479582383
  max_abs_torque: 35.48025826311607
  min_normal_force_mg: 0.45393999844396837
  max_friction_ratio: 0.59997331058515047
  swing_clearance_mid: 0.19294208668158017
  cost_of_transport: 0.17988005259792536
  torque_cost: 439.08151355852328
  zero_dynamics_eigenvalue: 0.46966107018855335
  impact_friction_ratio: 0.4386371412316199
  liftoff_velocity: 0.47552308023341255
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --out gaits/library (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: c1e80fb-dirty
  date: 2026-12-13T13:41:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 439.079
  max_constraint_violation: 3.65908e-06
  feasible: true
  evaluations: 2329
  seconds: 0.611331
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
  constraint.periodicity: -3.65908e-06
  constraint.eigenvalue: -0.430339
  constraint.phase_velocity: -4.37041
  constraint.torque_q31: -0.963051
  constraint.torque_q32: -0.944051
  constraint.torque_q41: -0.991196
  constraint.torque_q42: -0.9799
  constraint.normal_force: -0.253939
  constraint.friction+: -1.16757e-05
  constraint.friction-: -0.390384
  constraint.clearance: -0.117646
  constraint.clearance_mid: -2.85884
  constraint.swing_descent: -5.10496
  constraint.impact_friction+: -0.951157
  constraint.impact_friction-: -0.147772
  constraint.liftoff: -0.29624
