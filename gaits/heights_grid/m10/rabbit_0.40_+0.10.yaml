format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.31425907163794775
  theta_minus: 0.22808279426170142
bezier:
  degree: 5
  coefficients:
    q31: [-1.0369756839221067, -1.7355334116825651, -0.63546042994970964, 0.18730281017207026, 0.42312874362036657, -0.10659381740186064]
    q32: [-0.10659381740186064, -0.91338146107459384, 1.0891908222720101, -1.5, -1.4999985, -1.0369756839221067]
    q41: [0.95182309577891844, 1.0096860823367702, 4.5067355007268117e-18, 0, 8.977931898667278e-18, 0.17574309453772471]
    q42: [0.17574309453772471, 0.41406809836320685, 1.8, 0.73418385800324626, 1.8, 0.95182309577891844]
properties:
  dtheta_plus: 0.37269574659719051
  step_length: 0.39999999999999991
  step_height: 0.10000000000000001
  step_duration: 1.3333302488574446
  speed: 0.3000006940086804
  max_abs_torque: 82.00782522476544
  min_normal_force_mg: 1.0774804155330433
  max_friction_ratio: 0.29087025622701135
  swing_clearance_mid: 0.15643847336614708
  cost_of_transport: 0.73038752576492105
  torque_cost: 7104.6824112909162
  zero_dynamics_eigenvalue: 0.57421715037810395
  impact_friction_ratio: 0.31720652177393188
  liftoff_velocity: 0.13128504323938167
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7104.67
  max_constraint_violation: 1.05385e-06
  feasible: true
  evaluations: 4216
  seconds: 1.01509
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.1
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
  constraint.periodicity: 1.16752e-07
  constraint.eigenvalue: -0.325783
  constraint.phase_velocity: -1.53718
  constraint.torque_q31: -0.864717
  constraint.torque_q32: -0.911013
  constraint.torque_q41: -0.701099
  constraint.torque_q42: -0.986604
  constraint.normal_force: -0.87748
  constraint.friction+: -0.46328
  constraint.friction-: -0.307975
  constraint.torso: -1.121e-07
  constraint.clearance: 1.7688e-07
  constraint.corner_current_back: -2.49139
  constraint.corner_target_near: -2.37712
  constraint.clearance_mid: -2.12877
  constraint.swing_descent: -26.9254
  constraint.impact_friction+: -0.174238
  constraint.impact_friction-: -0.778956
  constraint.liftoff: -0.277371
  constraint.speed_min: 1.05385e-06
