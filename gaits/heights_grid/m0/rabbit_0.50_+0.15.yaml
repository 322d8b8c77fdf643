format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.39274796424214631
  theta_minus: 0.31458603679952241
bezier:
  degree: 5
  coefficients:
    q31: [-1.1656612620369053, -1.9365951958734264, -0.89770422764803204, 0.87158042225420707, 0.30279797419236576, 0.097459004508863994]
    q32: [0.097459004508863994, -0.14641668938765767, 1.0410158260510938, -1.5, -1.5, -1.1656612620369053]
    q41: [1.2, 1.2718605562548733, 5.6240295224791682e-18, 0.00054704533118093274, 1.2671031719617658, 0.088427468991798597]
    q42: [0.088427468991798597, -0.97113968946795515, 1.8, 1.787973288276022, 1.7874669257622833, 1.2]
properties:
  dtheta_plus: 0.63822972074003326
  step_length: 0.49999999999999994
  step_height: 0.14999999999999999
  step_duration: 1.2580390121287679
  speed: 0.39744395458288212
  max_abs_torque: 107.81218091268155
  min_normal_force_mg: 0.46432798211910575
  max_friction_ratio: 0.50000009674833035
  swing_clearance_mid: 0.16068578904164538
  cost_of_transport: 1.1672738871886688
  torque_cost: 10812.618640977549
  zero_dynamics_eigenvalue: 0.56205083612540574
  impact_friction_ratio: 0.46139831890513944
  liftoff_velocity: 0.12797371526934895
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 10812.6
  max_constraint_violation: 2.71047e-06
  feasible: true
  evaluations: 2099
  seconds: 0.520519
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.speed_min: 0.3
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
  constraint.periodicity: -2.71047e-06
  constraint.eigenvalue: -0.337949
  constraint.phase_velocity: -2.50665
  constraint.torque_q31: -0.65255
  constraint.torque_q32: -0.79031
  constraint.torque_q41: -0.483398
  constraint.torque_q42: -0.95248
  constraint.normal_force: -0.264326
  constraint.friction+: -0.144603
  constraint.friction-: 2.04088e-06
  constraint.torso: 5.26246e-14
  constraint.clearance: -4.21885e-14
  constraint.corner_current_back: -3.09413
  constraint.corner_target_near: -3.71902
  constraint.clearance_mid: -2.21372
  constraint.swing_descent: -26.185
  constraint.impact_friction+: -0.0350506
  constraint.impact_friction-: -0.872957
  constraint.liftoff: -0.220259
  constraint.speed_min: -0.325037
