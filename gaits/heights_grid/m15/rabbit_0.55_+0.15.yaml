format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4278527865212316
  theta_minus: 0.35234536695438257
bezier:
  degree: 5
  coefficients:
    q31: [-1.3185897619131079, -2.009341163718783, -0.70393015120036895, 0.35387202379164778, -0.10275634335222619, 0.045153218734628353]
    q32: [0.045153218734628353, 0.14728159127408008, 1.371121397609075, -1.5, -1.4579174279644296, -1.3185897619131079]
    q41: [1.2, 1.5114732971418485, 1.6383565375676853e-16, 5.1338666933083144e-18, 1.1927831357713317, 0.032910345655755444]
    q42: [0.032910345655755444, -1.2443784525025896, 1.8, 1.6485798642469078, 1.4593529088633779, 1.2]
properties:
  dtheta_plus: 0.6689260411149931
  step_length: 0.54999999999999993
  step_height: 0.14999999999999999
  step_duration: 1.3576685506882571
  speed: 0.40510623872165463
  max_abs_torque: 150.00026551244508
  min_normal_force_mg: 0.38472062528247247
  max_friction_ratio: 0.49998713531107031
  swing_clearance_mid: 0.18938273457297475
  cost_of_transport: 0.92206221427206947
  torque_cost: 13184.786627887714
  zero_dynamics_eigenvalue: 0.48815769366118567
  impact_friction_ratio: 0.36099479633048631
  liftoff_velocity: 0.057915550041456001
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 13184.8
  max_constraint_violation: 5.99114e-06
  feasible: true
  evaluations: 4609
  seconds: 0.775909
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.15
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
  constraint.periodicity: -1.27686e-06
  constraint.eigenvalue: -0.411842
  constraint.phase_velocity: -1.77668
  constraint.torque_q31: -0.715155
  constraint.torque_q32: -0.802369
  constraint.torque_q41: 5.99114e-06
  constraint.torque_q42: -0.957915
  constraint.normal_force: -0.18472
  constraint.friction+: -0.384716
  constraint.friction-: -3.7482e-06
  constraint.torso: -2.64335e-06
  constraint.clearance: 1.15023e-06
  constraint.corner_current_back: -2.79091
  constraint.corner_target_near: -1.87814
  constraint.clearance_mid: -2.78765
  constraint.swing_descent: -15.2109
  constraint.impact_friction+: -0.130747
  constraint.impact_friction-: -0.809842
  constraint.liftoff: -0.0776177
  constraint.speed_min: -0.350381
