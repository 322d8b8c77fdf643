format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17098160731887563
  theta_minus: 0.20873565416874329
bezier:
  degree: 5
  coefficients:
    q31: [-0.31549092320783445, -0.088379097835066561, -0.0050373389932860538, 0.030164520853089519, 0.093317747505334975, 0.1295306591139406]
    q32: [0.1295306591139406, 0.10637966393859148, -0.37600746105106836, -0.83662723843531384, -0.66453417435641682, -0.31549092320783445]
    q41: [0.286545097235538, 0.024139739578745711, 1.1156951534694253e-15, 8.1640301370262177e-16, 4.7719762950886543e-15, 0.15593645556722577]
    q42: [0.15593645556722577, 0.36845382064619076, 1.7999999999999994, 1.7999999999999998, 1.1386667108832755, 0.286545097235538]
properties:
  dtheta_plus: 0.82305132019820115
  step_length: 0.29999999999999999
  step_duration: 0.73889716403850403
  speed: 0.40601049049955068
  max_abs_torque: 15.778984784498364
  min_normal_force_mg: 0.68403450792126852
  max_friction_ratio: 0.32540864122312918
  swing_clearance_mid: 0.19662335943029094
  cost_of_transport: 0.16046190980079778
  torque_cost: 107.85074696844156
  zero_dynamics_eigenvalue: 0.69882478868015563
  impact_friction_ratio: 0.30668423586596172
  liftoff_velocity: 0.45423938176058443
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.63 m) (step 0.3 m, degree 5, started from the neighbouring load's rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 107.85
  max_constraint_violation: 4.52657e-06
  feasible: true
  evaluations: 589
  seconds: 0.284413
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
  constraint.periodicity: -4.52657e-06
  constraint.eigenvalue: -0.201175
  constraint.phase_velocity: -2.24104
  constraint.torque_q31: -0.994567
  constraint.torque_q32: -0.997846
  constraint.torque_q41: -0.997581
  constraint.torque_q42: -0.988934
  constraint.normal_force: -0.484029
  constraint.friction+: -0.217017
  constraint.friction-: -0.370305
  constraint.clearance: -4.18032e-07
  constraint.clearance_mid: -2.93247
  constraint.swing_descent: -5.54886
  constraint.impact_friction+: -0.866835
  constraint.impact_friction-: -0.280424
  constraint.liftoff: -0.417869
