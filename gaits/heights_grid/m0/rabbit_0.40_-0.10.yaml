format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12816347948461915
  theta_minus: 0.4069175979686514
bezier:
  degree: 5
  coefficients:
    q31: [-0.091250874528579148, 0.10553140070808388, 0.1370668308830251, 0.27651131737326773, 0.20262335836718343, 0.1696385460177896]
    q32: [0.1696385460177896, 0.045241878774756619, -0.3776759362156818, -0.59741364177320799, -0.31877883073136926, -0.091250874528579148]
    q41: [0.14094357279722836, -0.047137458537626464, 0, 0, 0.38839589252658552, 0.68932688661103192]
    q42: [0.68932688661103192, 1.090709551877219, 1.8, 1.8, 0.88280465760267834, 0.14094357279722836]
properties:
  dtheta_plus: 0.88739074676716245
  step_length: 0.39999999999999997
  step_height: -0.10000000000000001
  step_duration: 0.59465119442626102
  speed: 0.67266324149223833
  max_abs_torque: 9.1918248355393928
  min_normal_force_mg: 0.19300808151567111
  max_friction_ratio: 0.36429878744196204
  swing_clearance_mid: 0.22273731183099427
  cost_of_transport: 0.14086607029399151
  torque_cost: 69.833569639434529
  zero_dynamics_eigenvalue: 0.34953167983841504
  impact_friction_ratio: 0.24069651400555994
  liftoff_velocity: 0.74626680156594349
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 69.8332
  max_constraint_violation: 6.5938e-06
  feasible: true
  evaluations: 681
  seconds: 0.110039
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -6.5938e-06
  constraint.eigenvalue: -0.550468
  constraint.phase_velocity: -9.82186
  constraint.torque_q31: -0.998729
  constraint.torque_q32: -0.996431
  constraint.torque_q41: -0.997195
  constraint.torque_q42: -0.996249
  constraint.normal_force: 3.38743e-06
  constraint.friction+: -0.037196
  constraint.friction-: -0.148563
  constraint.torso: -0.821026
  constraint.reach: -0.4
  constraint.clearance: -1.17375e-07
  constraint.corner_previous_front: -0.278093
  constraint.corner_current_front: -3.02859
  constraint.clearance_mid: -3.45475
  constraint.swing_descent: -5.94018
  constraint.impact_friction+: -0.72013
  constraint.impact_friction-: -0.252104
  constraint.liftoff: -0.407783
  constraint.speed_min: -1.24222
