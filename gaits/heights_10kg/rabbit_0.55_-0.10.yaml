format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19287241679636813
  theta_minus: 0.52638790951288184
bezier:
  degree: 5
  coefficients:
    q31: [-0.20893361220049589, 0.025419949021532828, 0.1233041083557293, 0.14461373380553544, 0.33618696723271224, 0.42358341166803365]
    q32: [0.42358341166803365, 0.30531068000786649, -0.16767050305923095, -0.83930693386628152, -0.57679442138627313, -0.20893361220049589]
    q41: [0.13921025243640253, -0.040960185202950944, 2.4353658365395148e-16, 0, 0.084770536498993451, 0.31269685731784341]
    q42: [0.31269685731784341, 0.75977174893398147, 1.8, 1.8, 1.1620123126640127, 0.13921025243640253]
properties:
  dtheta_plus: 1.1944542902771531
  step_length: 0.55000000000000016
  step_height: -0.10000000000000001
  step_duration: 0.63352440068565608
  speed: 0.86815914178639619
  max_abs_torque: 22.938216763552138
  min_normal_force_mg: 0.200000022838452
  max_friction_ratio: 0.50004657201874503
  swing_clearance_mid: 0.22987119266940981
  cost_of_transport: 0.15082369266352114
  torque_cost: 85.483186759056579
  zero_dynamics_eigenvalue: 0.38386530184241174
  impact_friction_ratio: 0.30282297464950292
  liftoff_velocity: 0.76912987595303728
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 85.4832
  max_constraint_violation: 9.33125e-06
  feasible: true
  evaluations: 545
  seconds: 0.174263
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: 6.22941e-07
  constraint.eigenvalue: -0.516135
  constraint.phase_velocity: -16.0502
  constraint.torque_q31: -0.997026
  constraint.torque_q32: -0.996634
  constraint.torque_q41: -0.999278
  constraint.torque_q42: -0.976615
  constraint.normal_force: -2.87883e-07
  constraint.friction+: 9.33125e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.91076
  constraint.clearance: 8.17502e-07
  constraint.corner_previous_front: -0.273403
  constraint.corner_current_front: -3.43496
  constraint.clearance_mid: -3.59742
  constraint.swing_descent: -3.62695
  constraint.impact_friction+: -0.768365
  constraint.impact_friction-: -0.188714
  constraint.liftoff: -0.336974
