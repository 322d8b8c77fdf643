format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13389598710090578
  theta_minus: 0.69543958614665025
bezier:
  degree: 5
  coefficients:
    q31: [-0.070936938236566605, 0.15600791365891958, 0.14189542514993966, 0.45644387533544095, 0.45635486156414934, 0.54731610092497451]
    q32: [0.54731610092497451, 0.47095687096361055, -0.24342340791243963, -0.41027852034636475, -0.39921746680487391, -0.070936938236566605]
    q41: [0.12642611037445792, -0.038363456703651155, 1.8767777833740497e-16, 0.032606001775928643, 0.36115239058969739, 0.54859117854648787]
    q42: [0.54859117854648787, 0.87131265027688054, 1.8, 1.8, 1.2935210291866688, 0.12642611037445792]
properties:
  dtheta_plus: 1.2586562264214971
  step_length: 0.60000000000000009
  step_height: -0.20000000000000001
  step_duration: 0.57234154178614605
  speed: 1.0483250929637893
  max_abs_torque: 39.863308042930427
  min_normal_force_mg: 0.19666784504123358
  max_friction_ratio: 0.36591358502751764
  swing_clearance_mid: 0.25241479069032269
  cost_of_transport: 0.21889642048480257
  torque_cost: 167.8295545837467
  zero_dynamics_eigenvalue: 0.29773203959382466
  impact_friction_ratio: 0.24150602717809425
  liftoff_velocity: 0.76726262987943328
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 167.829
  max_constraint_violation: 8.73146e-06
  feasible: true
  evaluations: 529
  seconds: 0.085824
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.2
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
  constraint.periodicity: -8.73146e-06
  constraint.eigenvalue: -0.602268
  constraint.phase_velocity: -25.3621
  constraint.torque_q31: -0.995743
  constraint.torque_q32: -0.992496
  constraint.torque_q41: -0.988229
  constraint.torque_q42: -0.929374
  constraint.normal_force: 6.25075e-06
  constraint.friction+: -0.0407423
  constraint.friction-: -0.127981
  constraint.torso: -0.789713
  constraint.reach: -0.4
  constraint.clearance: -3.45988e-07
  constraint.corner_previous_front: -0.0320124
  constraint.corner_current_front: -3.82056
  constraint.clearance_mid: -4.0483
  constraint.swing_descent: -4.87506
  constraint.impact_friction+: -0.720784
  constraint.impact_friction-: -0.25127
  constraint.liftoff: -0.268219
  constraint.speed_min: -2.49444
