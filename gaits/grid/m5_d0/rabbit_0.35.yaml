format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20205354064670161
  theta_minus: 0.24142206866600219
bezier:
  degree: 5
  coefficients:
    q31: [-0.38657896953712512, -0.16620370481584978, -0.07191738160600944, 0.085402571990191106, 0.075356131716861854, 0.15069258075310438]
    q32: [0.15069258075310438, 0.1661117412145911, -0.19490369642944594, -0.74920402221903259, -0.74979768853118756, -0.38657896953712512]
    q41: [0.28237058975237928, 0.041337970012852776, 9.1905409879766718e-20, 1.586182119682038e-16, 9.0123438584319434e-16, 0.094778707797327846]
    q42: [0.094778707797327846, 0.23256894089265545, 1.3706594622720785, 1.8000018, 1.2107659820805097, 0.28237058975237928]
properties:
  dtheta_plus: 0.89907791061210174
  step_length: 0.34999999999999998
  step_duration: 0.78464947783049499
  speed: 0.44605904915367728
  max_abs_torque: 14.173241999995877
  min_normal_force_mg: 0.76014577952567919
  max_friction_ratio: 0.32325063438136786
  swing_clearance_mid: 0.16602858458989833
  cost_of_transport: 0.14134708984030628
  torque_cost: 117.0218742702554
  zero_dynamics_eigenvalue: 0.6894520914050104
  impact_friction_ratio: 0.35489961293609146
  liftoff_velocity: 0.4449980482282706
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0 m) (step 0.35 m, degree 5, started from the neighbouring load's rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 117.02
  max_constraint_violation: 9.79441e-06
  feasible: true
  evaluations: 537
  seconds: 0.248921
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -9.79441e-06
  constraint.eigenvalue: -0.210548
  constraint.phase_velocity: -2.90791
  constraint.torque_q31: -0.991072
  constraint.torque_q32: -0.995641
  constraint.torque_q41: -0.998099
  constraint.torque_q42: -0.991567
  constraint.normal_force: -0.560136
  constraint.friction+: -0.251168
  constraint.friction-: -0.362581
  constraint.clearance: 8.75843e-07
  constraint.clearance_mid: -2.32057
  constraint.swing_descent: -4.45949
  constraint.impact_friction+: -0.899907
  constraint.impact_friction-: -0.230985
  constraint.liftoff: -0.392855
