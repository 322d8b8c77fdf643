format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.6165375938537051
  theta_minus: 0.32621570432833402
bezier:
  degree: 5
  coefficients:
    q31: [-1.5539766813690912, -2.4911515396289508, -0.032022377274675828, -0.25275784909910048, 0.015115193787552921, -0.12567827757383704]
    q32: [-0.12567827757383704, -0.42081154944734322, 1.4233395234814639, -1.5, -1.5, -1.5539766813690912]
    q41: [1.1014639039374339, 1.6507407425756411, 0, 1.1612005452051532e-06, 0.665773167466571, 0.1303736927110038]
    q42: [0.1303736927110038, -0.55593251439675218, 1.7999999038763168, 1.7999997491898041, 1.2798593692159446, 1.1014639039374339]
properties:
  dtheta_plus: 0.20455344550993659
  step_length: 0.64999999999999991
  step_height: 0.20000000000000001
  step_duration: 922327.19118684216
  speed: 7.0473906246175602e-07
  max_abs_torque: 56.445634916750414
  min_normal_force_mg: 0.6245116736594486
  max_friction_ratio: 0.40776986221766603
  swing_clearance_mid: 0.19577665979344047
  cost_of_transport: 0.60601568587301635
  torque_cost: 2715259751.0282159
  zero_dynamics_eigenvalue: 0.37439874412722246
  impact_friction_ratio: 0.042650201206996717
  liftoff_velocity: 0.019542985658575835
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.40786e+09
  max_constraint_violation: 24.1265
  feasible: false
  evaluations: 1330
  seconds: 0.386724
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.2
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
  constraint.periodicity: -0.592592
  constraint.eigenvalue: -0.525601
  constraint.phase_velocity: 24.1265
  constraint.torque_q31: -0.540621
  constraint.torque_q32: -0.847934
  constraint.torque_q41: -0.442408
  constraint.torque_q42: -0.96851
  constraint.normal_force: -0.408637
  constraint.friction+: -0.323516
  constraint.friction-: 0.0445347
  constraint.torso: 0.0527042
  constraint.contact_pull: 0.0133464
  constraint.reach: -0.301664
  constraint.clearance: 0.181925
  constraint.corner_current_back: -3.29924
  constraint.corner_target_near: -1.08877
  constraint.clearance_mid: -2.91553
  constraint.swing_descent: -11.9616
  constraint.touchdown_forward: -4.4443
  constraint.impact_friction+: -0.456934
  constraint.impact_friction-: -0.542157
  constraint.liftoff: -0.071877
  constraint.speed_min: 0.999995
