format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12816348237687486
  theta_minus: 0.4069175955055207
bezier:
  degree: 5
  coefficients:
    q31: [-0.091250895784741826, 0.10553137491159365, 0.1370668059415254, 0.27651132121010841, 0.20262332218572857, 0.16963852457527373]
    q32: [0.16963852457527373, 0.045241885625249528, -0.37767598036407818, -0.59741367779511967, -0.31877886282301254, -0.091250895784741826]
    q41: [0.14094358190747566, -0.047137418348888044, 1.8269733048666809e-17, 1.8774723503907982e-17, 0.38839591752823838, 0.68932689695223581]
    q42: [0.68932689695223581, 1.0907095294922171, 1.8, 1.8, 0.88280464025277405, 0.14094358190747566]
properties:
  dtheta_plus: 0.88739077524338561
  step_length: 0.40000000000000008
  step_height: -0.10000000000000001
  step_duration: 0.5946511885970116
  speed: 0.6726632480862248
  max_abs_torque: 9.1918234423434626
  min_normal_force_mg: 0.19300808156552382
  max_friction_ratio: 0.36429915023502585
  swing_clearance_mid: 0.22273730631549318
  cost_of_transport: 0.14086606728176587
  torque_cost: 69.833569626349671
  zero_dynamics_eigenvalue: 0.34953168013681551
  impact_friction_ratio: 0.24069650373327434
  liftoff_velocity: 0.74626679629836046
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 69.8332
  max_constraint_violation: 6.59382e-06
  feasible: true
  evaluations: 681
  seconds: 0.162974
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.1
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
  constraint.periodicity: -6.59382e-06
  constraint.eigenvalue: -0.550468
  constraint.phase_velocity: -9.82186
  constraint.torque_q31: -0.998729
  constraint.torque_q32: -0.996431
  constraint.torque_q41: -0.997195
  constraint.torque_q42: -0.996249
  constraint.normal_force: 3.38748e-06
  constraint.friction+: -0.0371959
  constraint.friction-: -0.148563
  constraint.torso: -0.821026
  constraint.clearance: -1.17364e-07
  constraint.corner_previous_front: -0.278093
  constraint.corner_current_front: -3.02859
  constraint.clearance_mid: -3.45475
  constraint.swing_descent: -5.94018
  constraint.impact_friction+: -0.72013
  constraint.impact_friction-: -0.252104
  constraint.liftoff: -0.407783
  constraint.speed_min: -1.24222
