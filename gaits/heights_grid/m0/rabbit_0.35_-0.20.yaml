format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.079927467469239552
  theta_minus: 0.44853975616655661
bezier:
  degree: 5
  coefficients:
    q31: [0.053475815778945668, 0.25310729658165088, 0.1749322843553294, 0.37462178277717573, 0.14445269426006691, 0.060995048045807049]
    q32: [0.060995048045807049, -0.076790738507843126, -0.48776330422011049, -0.18674074301550966, -0.14914071157188291, 0.053475815778945668]
    q41: [0.15810401726213011, -0.18099687156048969, 1.4859866923618654e-16, 0.39921683737324482, 0.89546231547647348, 1.2]
    q42: [1.2, 1.5173439249507683, 1.8, 1.8, 1.0320279326704163, 0.15810401726213011]
properties:
  dtheta_plus: 0.56803836767230076
  step_length: 0.35000000000000003
  step_height: -0.20000000000000001
  step_duration: 0.68673489281075573
  speed: 0.50965809901907799
  max_abs_torque: 25.352528735488576
  min_normal_force_mg: 0.19891258256476013
  max_friction_ratio: 0.21879085504437634
  swing_clearance_mid: 0.24568129050212978
  cost_of_transport: 0.3699712400570111
  torque_cost: 305.01571826843536
  zero_dynamics_eigenvalue: 0.2134244292940905
  impact_friction_ratio: 0.16253371163335278
  liftoff_velocity: 0.58915022587511279
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 305.016
  max_constraint_violation: 3.69935e-06
  feasible: true
  evaluations: 714
  seconds: 0.116789
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -1.30691e-06
  constraint.eigenvalue: -0.686576
  constraint.phase_velocity: -4.30904
  constraint.torque_q31: -0.9944
  constraint.torque_q32: -0.994963
  constraint.torque_q41: -0.988364
  constraint.torque_q42: -0.971433
  constraint.normal_force: 3.69935e-06
  constraint.friction+: -0.0996602
  constraint.friction-: -0.08431
  constraint.torso: -0.592857
  constraint.reach: -0.4
  constraint.clearance: -1.00671e-06
  constraint.corner_previous_front: -0.195262
  constraint.corner_current_front: -2.95896
  constraint.clearance_mid: -3.91363
  constraint.swing_descent: -9.1411
  constraint.impact_friction+: -0.653952
  constraint.impact_friction-: -0.333095
  constraint.liftoff: -0.29114
  constraint.speed_min: -0.698862
