format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22803217801794184
  theta_minus: 0.50504422276591421
bezier:
  degree: 5
  coefficients:
    q31: [-0.12864956407438613, -0.59162126726326636, 0.52796678998662616, 0.1928277082482541, 0.17233724365018152, 0.065052842365271618]
    q32: [0.065052842365271618, -0.64787843106798404, -0.74574082996984792, -0.7920726326377644, -0.33544731788681942, -0.12864956407438613]
    q41: [0.12112106172610783, -0.15888070080406674, 0, 0.68301796560314088, 0.97161088910826665, 1.1998690504145044]
    q42: [1.1998690504145044, 1.4154440314497938, 1.8, 1.3027545583869289, 0.65306478101708065, 0.12112106172610783]
properties:
  dtheta_plus: 0.39747826601552755
  step_length: 0.49999999999999989
  step_height: -0.20000000000000001
  step_duration: 1.5485475241606326
  speed: 0.32288321294563921
  max_abs_torque: 95.92675706812301
  min_normal_force_mg: 1.0546291747911243
  max_friction_ratio: 0.27718220248767783
  swing_clearance_mid: 0.15950067055737749
  cost_of_transport: 0.55614983103059479
  torque_cost: 5520.5501046304198
  zero_dynamics_eigenvalue: 0.39446598313701892
  impact_friction_ratio: 0.16861401284158817
  liftoff_velocity: 0.33026711334164272
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5520.55
  max_constraint_violation: 9.51153e-06
  feasible: true
  evaluations: 1904
  seconds: 0.471804
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.2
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
  constraint.periodicity: -6.26174e-08
  constraint.eigenvalue: -0.505534
  constraint.phase_velocity: -0.000585263
  constraint.torque_q31: -0.865071
  constraint.torque_q32: -0.990324
  constraint.torque_q41: -0.591241
  constraint.torque_q42: -0.997948
  constraint.normal_force: -0.854629
  constraint.friction+: -0.23499
  constraint.friction-: -0.497717
  constraint.torso: -0.534557
  constraint.contact_pull: 5.35869e-06
  constraint.reach: -0.388554
  constraint.clearance: 2.6882e-07
  constraint.corner_previous_front: 9.51153e-06
  constraint.corner_current_front: -3.53816
  constraint.clearance_mid: -2.19001
  constraint.swing_descent: -7.11974
  constraint.touchdown_forward: -4.93027e-07
  constraint.impact_friction+: -0.659307
  constraint.impact_friction-: -0.326773
  constraint.liftoff: -0.196802
  constraint.speed_min: -0.0762783
