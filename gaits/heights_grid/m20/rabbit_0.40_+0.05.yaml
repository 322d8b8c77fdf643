format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.31001986247672392
  theta_minus: 0.20948731492082079
bezier:
  degree: 5
  coefficients:
    q31: [-0.90152335656254834, -0.96185899192286894, -0.3529469041516351, 0.26909800606175788, -0.19016339257908418, -0.16464222403769929]
    q32: [-0.16464222403769929, -0.38450041239498201, -0.037365508106666133, -1.0272888782553602, -1.4999999999999976, -0.90152335656254834]
    q41: [0.57506334217045263, 0.55232527340553117, 0, 6.4618449480136074e-20, 1.731470869459351e-19, 0.14031543191584395]
    q42: [0.14031543191584395, 0.40423387558781942, 1.7999999999998892, 1.8, 1.8, 0.57506334217045263]
properties:
  dtheta_plus: 0.62756887194698119
  step_length: 0.39999999999999986
  step_height: 0.050000000000000003
  step_duration: 1.2688343501822035
  speed: 0.31524997722717724
  max_abs_torque: 62.553952288785538
  min_normal_force_mg: 1.067542873415513
  max_friction_ratio: 0.31857178990947366
  swing_clearance_mid: 0.2244255981775258
  cost_of_transport: 0.42038241289852862
  torque_cost: 2837.6735951653277
  zero_dynamics_eigenvalue: 0.59714548690976965
  impact_friction_ratio: 0.18131686612637513
  liftoff_velocity: 0.29335167383737781
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2837.67
  max_constraint_violation: 2.80588e-06
  feasible: true
  evaluations: 2264
  seconds: 0.376837
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.05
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
  constraint.periodicity: -2.80588e-06
  constraint.eigenvalue: -0.302855
  constraint.phase_velocity: -0.246727
  constraint.torque_q31: -0.826419
  constraint.torque_q32: -0.931497
  constraint.torque_q41: -0.865452
  constraint.torque_q42: -0.974781
  constraint.normal_force: -0.867541
  constraint.friction+: -0.193682
  constraint.friction-: -0.488504
  constraint.torso: -0.409534
  constraint.clearance: -2.05096e-08
  constraint.corner_current_back: -4.34161
  constraint.corner_target_near: -0.234339
  constraint.clearance_mid: -3.48851
  constraint.swing_descent: -13.6357
  constraint.impact_friction+: -0.670386
  constraint.impact_friction-: -0.31357
  constraint.liftoff: -0.296191
  constraint.speed_min: -0.050861
