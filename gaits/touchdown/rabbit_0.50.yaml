format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3151431864695185
  theta_minus: 0.32148667778479478
bezier:
  degree: 5
  coefficients:
    q31: [-0.63988927756883651, -0.74223177358575398, -0.37554433705241785, 0.21091923195945025, -0.067314476883478636, 0.037945208480825776]
    q32: [0.037945208480825776, 0.015282714212430642, -0.33271395334935339, -0.82215813653577885, -0.74016257927623474, -0.63988927756883651]
    q41: [0.14256368495791141, 0.46940107298642597, 6.6703844596276152e-21, 4.3622196783596467e-20, 6.7762635780344027e-21, 0.060154441367213381]
    q42: [0.060154441367213381, 0.19801239577357585, 1.322950922268131, 1.5199836475292881, 0.074620787964519431, 0.14256368495791141]
properties:
  dtheta_plus: 0.97824817576049794
  step_length: 0.50000000000000011
  step_duration: 1.0478113012942363
  speed: 0.47718515669988459
  max_abs_torque: 42.470215785581949
  min_normal_force_mg: 0.63566295352945523
  max_friction_ratio: 0.59999995384109006
  swing_clearance_mid: 0.092196922942317794
  cost_of_transport: 0.10351914642728262
  torque_cost: 486.43449301567568
  zero_dynamics_eigenvalue: 0.60892469936753801
  impact_friction_ratio: 0.23519448379282942
  liftoff_velocity: 0.40444815829781788
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --touchdown-forward 0 --out gaits/touchdown (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 2431fc5
  date: 2026-12-22T10:09:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 486.433
  max_constraint_violation: 1.64515e-06
  feasible: true
  evaluations: 2550
  seconds: 0.390364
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
  constraint.periodicity: -1.64515e-06
  constraint.eigenvalue: -0.291075
  constraint.phase_velocity: -2.52463
  constraint.torque_q31: -0.919834
  constraint.torque_q32: -0.985034
  constraint.torque_q41: -0.97937
  constraint.torque_q42: -0.956499
  constraint.normal_force: -0.435662
  constraint.friction+: 5.81863e-07
  constraint.friction-: -0.280493
  constraint.clearance: -5.11953e-08
  constraint.clearance_mid: -0.843938
  constraint.swing_descent: -3.88817
  constraint.touchdown_forward: 3.07655e-08
  constraint.impact_friction+: -0.813011
  constraint.impact_friction-: -0.355116
  constraint.liftoff: -0.289173
