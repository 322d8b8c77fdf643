format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25814662859340465
  theta_minus: 0.44800406059406117
bezier:
  degree: 5
  coefficients:
    q31: [-0.33965949944266416, -0.11599711901651563, 0.015301798088256161, 0.070296991342045978, 0.21899371595129277, 0.42735590140757845]
    q32: [0.42735590140757845, 0.44696774038886822, -0.054401051967717613, -0.88321144559743636, -0.77873840311828679, -0.33965949944266416]
    q41: [0.1641274677936912, 0.0016006399163547014, 2.8868232801186242e-17, 3.7816156507082662e-17, 0, 0.042398044468137636]
    q42: [0.042398044468137636, 0.22620834575364754, 1.775723357255826, 1.8, 1.2307968783226928, 0.1641274677936912]
properties:
  dtheta_plus: 1.1466948988028112
  step_length: 0.54999999999999982
  step_height: -0.050000000000000003
  step_duration: 0.82940507813789188
  speed: 0.6631259133773475
  max_abs_torque: 22.142526784416283
  min_normal_force_mg: 0.70282567842846755
  max_friction_ratio: 0.5000105441086744
  swing_clearance_mid: 0.2166554657306477
  cost_of_transport: 0.15172330171931583
  torque_cost: 124.03201735639493
  zero_dynamics_eigenvalue: 0.49290362801271809
  impact_friction_ratio: 0.37072636663395103
  liftoff_velocity: 0.59705131565961933
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 124.032
  max_constraint_violation: 7.3807e-06
  feasible: true
  evaluations: 766
  seconds: 0.123514
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.05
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
  constraint.periodicity: 4.98168e-07
  constraint.eigenvalue: -0.407096
  constraint.phase_velocity: -7.04283
  constraint.torque_q31: -0.993438
  constraint.torque_q32: -0.995871
  constraint.torque_q41: -0.99906
  constraint.torque_q42: -0.978209
  constraint.normal_force: -0.502826
  constraint.friction+: 7.3807e-06
  constraint.friction-: -0.346362
  constraint.torso: -0.896801
  constraint.reach: -0.4
  constraint.clearance: 1.15593e-06
  constraint.corner_previous_front: -0.821256
  constraint.corner_current_front: -3.13598
  constraint.clearance_mid: -3.33311
  constraint.swing_descent: -2.2504
  constraint.impact_friction+: -0.816428
  constraint.impact_friction-: -0.121212
  constraint.liftoff: -0.303124
  constraint.speed_min: -1.21042
