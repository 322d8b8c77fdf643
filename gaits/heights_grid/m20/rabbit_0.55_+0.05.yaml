format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40853231322576622
  theta_minus: 0.3068439069934582
bezier:
  degree: 5
  coefficients:
    q31: [-1.0927728066858731, -1.358265068313989, -0.50172451823355435, 0.41342206540423571, -0.27479672591326632, -0.15504449836462852]
    q32: [-0.15504449836462852, -0.30235436447162412, 0.021870395228787816, -0.46426440093671639, -1.4999999999999996, -1.0927728066858731]
    q41: [0.48753888526889511, 0.88032022460991399, 0, 2.2886045882302038e-17, 1.040192590265679e-16, 0.042834709064854801]
    q42: [0.042834709064854801, 0.19623221037061572, 1.8, 1.2304402424717196, 1.2436460795279538, 0.48753888526889511]
properties:
  dtheta_plus: 0.83803263125688254
  step_length: 0.55000000000000004
  step_height: 0.050000000000000003
  step_duration: 1.3608634124230556
  speed: 0.40415518190816047
  max_abs_torque: 79.541580687904258
  min_normal_force_mg: 0.98778907054937681
  max_friction_ratio: 0.49999997521589812
  swing_clearance_mid: 0.16936431367341478
  cost_of_transport: 0.35329429626696829
  torque_cost: 3232.3045395372055
  zero_dynamics_eigenvalue: 0.5247634335396979
  impact_friction_ratio: 0.30565246920005695
  liftoff_velocity: 0.26228367270803415
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3232.3
  max_constraint_violation: 2.29916e-06
  feasible: true
  evaluations: 461
  seconds: 0.0940551
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -2.29916e-06
  constraint.eigenvalue: -0.375237
  constraint.phase_velocity: -0.756215
  constraint.torque_q31: -0.719301
  constraint.torque_q32: -0.839442
  constraint.torque_q41: -0.929228
  constraint.torque_q42: -0.984621
  constraint.normal_force: -0.787788
  constraint.friction+: 5.43934e-07
  constraint.friction-: -0.353776
  constraint.torso: -0.167223
  constraint.clearance: -2.21156e-08
  constraint.corner_current_back: -2.47373
  constraint.corner_target_near: -2.77017e-08
  constraint.clearance_mid: -2.38729
  constraint.swing_descent: -6.79247
  constraint.impact_friction+: -0.770466
  constraint.impact_friction-: -0.18586
  constraint.liftoff: -0.188671
  constraint.speed_min: -0.347214
