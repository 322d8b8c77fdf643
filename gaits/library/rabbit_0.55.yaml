format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33490757952941308
  theta_minus: 0.37182865451072261
bezier:
  degree: 5
  coefficients:
    q31: [-0.88044016833056515, -0.97375733717427337, -0.53315588732485952, 0.20461252582526659, -0.13592902701493906, -0.021230506174205799]
    q32: [-0.021230506174205799, -0.11558552891740101, -0.24962855976894169, -0.30261809797611661, -1.1447251093660875, -0.88044016833056515]
    q41: [0.33030964706429705, 0.50059597342609663, 1.207021949837378e-19, 2.7020351017412181e-19, 5.4311752577945738e-18, 0.025362790831849641]
    q42: [0.025362790831849641, 0.15794404651183705, 0.9525699912454012, 1.1401377808390347, 1.1640794175321183, 0.33030964706429705]
properties:
  dtheta_plus: 0.97228322984906945
  step_length: 0.55000000000000004
  step_duration: 1.0074277312872884
  speed: 0.54594486822117905
  max_abs_torque: 35.105555014342549
  min_normal_force_mg: 0.44860609848354993
  max_friction_ratio: 0.59999939611218989
  swing_clearance_mid: 0.10979705405121604
  cost_of_transport: 0.12898997108850174
  torque_cost: 440.55269111024404
  zero_dynamics_eigenvalue: 0.51612985720472004
  impact_friction_ratio: 0.4745081735378146
  liftoff_velocity: 0.42655103799824484
provenance:
  command: rcbf gait library --out gaits/library (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: d53ae2a-dirty
  date: 2026-12-13T12:38:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 440.551
  max_constraint_violation: 2.25879e-06
  feasible: true
  evaluations: 1548
  seconds: 0.601408
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -2.25879e-06
  constraint.eigenvalue: -0.38387
  constraint.phase_velocity: -4.65953
  constraint.torque_q31: -0.962505
  constraint.torque_q32: -0.945226
  constraint.torque_q41: -0.990722
  constraint.torque_q42: -0.992622
  constraint.normal_force: -0.248605
  constraint.friction+: 7.13321e-08
  constraint.friction-: -0.361389
  constraint.clearance: -0.180085
  constraint.clearance_mid: -1.19594
  constraint.swing_descent: -7.06909
  constraint.impact_friction+: -0.970764
  constraint.impact_friction-: -0.113376
  constraint.liftoff: -0.274345
