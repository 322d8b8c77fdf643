format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10876271006187485
  theta_minus: 0.45303391861351144
bezier:
  degree: 5
  coefficients:
    q31: [-0.071511931771709364, 0.14854493535758131, -0.038129818204817395, 0.21576014767340693, 0.11596408067053449, 0.091209603020338426]
    q32: [0.091209603020338426, -0.016673979507131842, -0.77247615805217951, -0.54003086651347676, -0.34239977915855185, -0.071511931771709364]
    q41: [0.1272573265618232, -0.11441631846895253, 2.7705838899757325e-17, 0.2065774837437799, 0.63219905979525526, 0.92540751432850032]
    q42: [0.92540751432850032, 1.2863100692659202, 1.8, 1.8, 1.0045048815011193, 0.1272573265618232]
properties:
  dtheta_plus: 0.78068894029356017
  step_length: 0.39999999999999997
  step_height: -0.14999999999999999
  step_duration: 0.63576090291031817
  speed: 0.62916734603987567
  max_abs_torque: 19.347542409743518
  min_normal_force_mg: 0.19785670907608249
  max_friction_ratio: 0.25144976219883769
  swing_clearance_mid: 0.22630111751851287
  cost_of_transport: 0.26537093532901596
  torque_cost: 187.7585868249277
  zero_dynamics_eigenvalue: 0.27899515004748454
  impact_friction_ratio: 0.17646171277251224
  liftoff_velocity: 0.69926851674270174
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 187.759
  max_constraint_violation: 1.80986e-06
  feasible: true
  evaluations: 750
  seconds: 0.239918
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.15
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
  constraint.periodicity: 2.9459e-07
  constraint.eigenvalue: -0.621005
  constraint.phase_velocity: -6.6811
  constraint.torque_q31: -0.997082
  constraint.torque_q32: -0.988455
  constraint.torque_q41: -0.98911
  constraint.torque_q42: -0.983363
  constraint.normal_force: 1.80986e-06
  constraint.friction+: -0.0830498
  constraint.friction-: -0.110479
  constraint.clearance: -1.34824e-09
  constraint.corner_previous_front: -0.100683
  constraint.corner_current_front: -3.5378
  constraint.clearance_mid: -3.52602
  constraint.swing_descent: -6.92977
  constraint.impact_friction+: -0.666169
  constraint.impact_friction-: -0.318616
  constraint.liftoff: -0.337363
