format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.580768190981237
  theta_minus: -0.045654478312462637
bezier:
  degree: 5
  coefficients:
    q31: [-1.3158160630500493, -2.559304594119479, -0.33902073014152223, -0.12146429118690552, 0.45766246018110635, -0.45049508066197042]
    q32: [-0.45049508066197042, -1.8790456651778871, 0.67153435407981188, -1.5, -1.5, -1.3158160630500493]
    q41: [0.99228009728951305, 1.0980176217896156, 0, 0, 0, 0.33186555785090394]
    q42: [0.33186555785090394, 0.77985161125116909, 1.8, 1.8, 1.8, 0.99228009728951305]
properties:
  dtheta_plus: 0
  step_length: 0.35000000000000009
  step_height: 0.20000000000000001
  step_duration: 535113.71266877674
  speed: 6.540665875565819e-07
  max_abs_torque: 707.94141897018289
  min_normal_force_mg: -2.4299588615586418
  max_friction_ratio: 874.19028886825652
  swing_clearance_mid: 0.19143286411030475
  cost_of_transport: 5.6342297669201828
  torque_cost: 126003996873.23218
  zero_dynamics_eigenvalue: 0.49849778234953568
  impact_friction_ratio: 0.070091523760791891
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.25453e+11
  max_constraint_violation: 3203.8
  feasible: false
  evaluations: 462
  seconds: 0.137344
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.2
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
  constraint.periodicity: -1.71547
  constraint.eigenvalue: -0.401502
  constraint.phase_velocity: 3203.8
  constraint.torque_q31: 19.5121
  constraint.torque_q32: 4.4192
  constraint.torque_q41: 2.55017
  constraint.torque_q42: -0.88089
  constraint.normal_force: 2.62996
  constraint.friction+: -0.0369352
  constraint.friction-: 2.995
  constraint.torso: 0.170107
  constraint.clearance: 0.228586
  constraint.corner_current_back: -4.78594
  constraint.corner_target_near: -3.0055
  constraint.clearance_mid: -2.82866
  constraint.swing_descent: -35.4085
  constraint.impact_friction+: -0.428856
  constraint.impact_friction-: -0.568696
  constraint.liftoff: -0.336
  constraint.speed_min: 0.999998
