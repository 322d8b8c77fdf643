format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19601926141972009
  theta_minus: 0.29972784462238272
bezier:
  degree: 5
  coefficients:
    q31: [-0.24565664964952871, -0.16747759709891108, -0.10439531288523625, 0.28111689548704227, -0.23608380254137337, -0.25083372679315097]
    q32: [-0.25083372679315097, -0.35290783505536583, -0.99445118043170178, -0.82279023890212788, -0.58415907457063376, -0.24565664964952871]
    q41: [0.19815163362854971, -0.073080888172731562, 0, 0.45461381665662692, 1.0155755946217402, 1.2]
    q42: [1.2, 1.2845430620709506, 1.749903231086952, 1.8, 0.77837461899273808, 0.19815163362854971]
properties:
  dtheta_plus: 0.51036346509153263
  step_length: 0.34999999999999998
  step_height: -0.14999999999999999
  step_duration: 1.1666661080967107
  speed: 0.30000014363234312
  max_abs_torque: 80.354558861372993
  min_normal_force_mg: 0.98908151897640784
  max_friction_ratio: 0.40467512337129802
  swing_clearance_mid: 0.19791213413918368
  cost_of_transport: 0.66847252434664695
  torque_cost: 4520.6356078222434
  zero_dynamics_eigenvalue: 0.45725879831637434
  impact_friction_ratio: 0.10492071677373956
  liftoff_velocity: 0.32434111720225522
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4520.63
  max_constraint_violation: 6.18975e-06
  feasible: true
  evaluations: 3587
  seconds: 0.841138
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.15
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
  constraint.periodicity: -4.16023e-06
  constraint.eigenvalue: -0.442741
  constraint.phase_velocity: -0.502116
  constraint.torque_q31: -0.942632
  constraint.torque_q32: -0.980911
  constraint.torque_q41: -0.717723
  constraint.torque_q42: -0.998433
  constraint.normal_force: -0.789081
  constraint.friction+: -0.10316
  constraint.friction-: -0.538827
  constraint.torso: -0.762089
  constraint.contact_pull: 6.18975e-06
  constraint.reach: -0.4
  constraint.clearance: 1.2885e-08
  constraint.corner_previous_front: 2.2465e-07
  constraint.corner_current_front: -3.80761
  constraint.clearance_mid: -2.95824
  constraint.swing_descent: -8.33021
  constraint.touchdown_forward: -3.83892e-08
  constraint.impact_friction+: -0.601618
  constraint.impact_friction-: -0.392922
  constraint.liftoff: -0.239784
  constraint.speed_min: -2.15667e-05
