format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4517173360833654
  theta_minus: -0.0033787251832613219
bezier:
  degree: 5
  coefficients:
    q31: [-1.0761017908227306, -2.2819354756614594, -0.11984785369152567, -1.0333887799523997, 0.44759198249899707, -0.36225146545117914]
    q32: [-0.36225146545117914, -1.8211397555022253, -1.3525898972254458, 0.11776375833516528, -1.371576069203412, -1.0761017908227306]
    q41: [1.0450153628606453, 1.3162779401754536, 1.895744311743856e-13, 0.32104660954378833, 2.5784665749273577e-13, 0.51399193391775078]
    q42: [0.51399193391775078, 1.3044194517047578, 1.7999999999998337, 0.52918461890155344, 1.7999999999998217, 1.0450153628606453]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999993
  step_height: 0.14999999999999999
  step_duration: 448338.610900103
  speed: 6.6913710464888939e-07
  max_abs_torque: 39.449996560968216
  min_normal_force_mg: 0.54792414940521961
  max_friction_ratio: 0.24844711282377166
  swing_clearance_mid: 0.12116546188839061
  cost_of_transport: 0.63477211245245646
  torque_cost: 1190411787.9885762
  zero_dynamics_eigenvalue: 0.4960784546109972
  impact_friction_ratio: 0.20128690428669349
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, height 0.15 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 13481.3
  max_constraint_violation: 0.910206
  feasible: false
  evaluations: 1864
  seconds: 0.334392
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.15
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
  constraint.periodicity: -0.910206
  constraint.eigenvalue: -0.403922
  constraint.phase_velocity: 0.241931
  constraint.torque_q31: -0.0120366
  constraint.torque_q32: -0.742304
  constraint.torque_q41: -0.867059
  constraint.torque_q42: -0.977277
  constraint.normal_force: 0.82905
  constraint.friction+: 0.625778
  constraint.friction-: 0.00327152
  constraint.torso: -0.0818937
  constraint.reach: 0.00143679
  constraint.clearance: 0.0761705
  constraint.corner_current_back: -2.51613
  constraint.corner_target_near: -1.14463
  constraint.clearance_mid: -1.42331
  constraint.swing_descent: -38.8396
  constraint.impact_friction+: -0.29284
  constraint.impact_friction-: -0.687498
  constraint.liftoff: -0.383022
  constraint.speed_min: -0.30255
