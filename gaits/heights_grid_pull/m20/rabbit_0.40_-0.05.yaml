format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.21119135886988355
  theta_minus: 0.30725566022176037
bezier:
  degree: 5
  coefficients:
    q31: [-0.1749792423317385, -0.049768920767612135, -0.077686260096104548, 0.10667601745802156, -0.0023680603592792226, 0.073793990855589242]
    q32: [0.073793990855589242, 0.094232204909767678, -0.60207792330277077, -0.85505951290641458, -0.35456381652349739, -0.1749792423317385]
    q41: [0.027103425359581629, 0.028971193736147097, 2.4881592825595072e-21, 6.6174449004242214e-21, 0.39980382031719236, 0.56645099716821401]
    q42: [0.56645099716821401, 0.74557597354329475, 1.3782430714861145, 0.83267524762761613, 1.6940658945086007e-20, 0.027103425359581629]
properties:
  dtheta_plus: 0.81827276335842969
  step_length: 0.40000000000000002
  step_height: -0.050000000000000003
  step_duration: 1.2324805498621463
  speed: 0.32454873226578729
  max_abs_torque: 43.274736438053594
  min_normal_force_mg: 1.1337467639593681
  max_friction_ratio: 0.36297807303245705
  swing_clearance_mid: 0.067871299797363449
  cost_of_transport: 0.22423883861818703
  torque_cost: 1233.7597855290305
  zero_dynamics_eigenvalue: 0.55158246680213807
  impact_friction_ratio: 0.1592401946441136
  liftoff_velocity: 0.44824647376360954
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1233.76
  max_constraint_violation: 1.27956e-06
  feasible: true
  evaluations: 2924
  seconds: 0.499273
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: 1.82273e-07
  constraint.eigenvalue: -0.348418
  constraint.phase_velocity: -1.0041e-05
  constraint.torque_q31: -0.965782
  constraint.torque_q32: -0.958483
  constraint.torque_q41: -0.916769
  constraint.torque_q42: -0.993102
  constraint.normal_force: -0.938968
  constraint.friction+: -0.186235
  constraint.friction-: -0.53002
  constraint.torso: -0.913663
  constraint.contact_pull: 2.38069e-07
  constraint.reach: -0.195394
  constraint.clearance: 1.27956e-06
  constraint.corner_previous_front: 4.52145e-08
  constraint.corner_current_front: -1.10775
  constraint.clearance_mid: -0.357426
  constraint.swing_descent: -5.24273
  constraint.touchdown_forward: -3.58467
  constraint.impact_friction+: -0.651038
  constraint.impact_friction-: -0.33652
  constraint.liftoff: -0.340049
  constraint.speed_min: -0.0818278
