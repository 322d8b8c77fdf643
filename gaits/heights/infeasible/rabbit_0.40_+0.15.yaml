format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33817385499735952
  theta_minus: 0.22997952630430846
bezier:
  degree: 5
  coefficients:
    q31: [-1.5381744549973595, -2.3727729681575762, -1.5, 0.53735405187045537, 0.29331619964076733, -0.49488980818131623]
    q32: [-0.49488980818131623, -1.3969728258106011, 1.5, -1.1478504852824025, -1.5, -1.5381744549973595]
    q41: [1.2000012, 1.3508423723929359, 0, 0.28818493454778171, 0, 0.24973866897124938]
    q42: [0.24973866897124938, 0.51219638876947426, 1.8, 1.8, 1.7999999999891751, 1.2000012]
properties:
  dtheta_plus: 0.45110688598598708
  step_length: 0.40000000000000013
  step_height: 0.14999999999999999
  step_duration: 196013.93379516967
  speed: 2.0406712535956323e-06
  max_abs_torque: 239102.0656195349
  min_normal_force_mg: 0.29935377787542439
  max_friction_ratio: 10.337370136229632
  swing_clearance_mid: 0.39414355374582155
  cost_of_transport: 4667.3562413474847
  torque_cost: 784893170426.9541
  zero_dynamics_eigenvalue: 29499.624161160511
  impact_friction_ratio: 0.33850751759038189
  liftoff_velocity: 0.095006142338284513
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.36867e+18
  max_constraint_violation: 1.04886e+10
  feasible: false
  evaluations: 659
  seconds: 0.139911
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -7756.52
  constraint.eigenvalue: 29498.7
  constraint.phase_velocity: 1.04886e+10
  constraint.torque_q31: 1.40001e+09
  constraint.torque_q32: 5.84392e+08
  constraint.torque_q41: 3.2704e+08
  constraint.torque_q42: 1.44234e+07
  constraint.normal_force: 13528.5
  constraint.friction+: 20384.5
  constraint.friction-: 22096.7
  constraint.clearance: 0.0129023
  constraint.corner_current_back: -4.79633
  constraint.corner_target_near: -2.24338
  constraint.clearance_mid: -6.88287
  constraint.swing_descent: -21.5848
  constraint.impact_friction+: -0.247686
  constraint.impact_friction-: -0.888957
  constraint.liftoff: -0.195064
