format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33327495124737283
  theta_minus: 0.25227506402624611
bezier:
  degree: 5
  coefficients:
    q31: [-0.97102599945828871, -1.055975284250092, -0.47875040169865907, 0.36729396342456544, -0.17803824767545379, -0.1413878677234241]
    q32: [-0.1413878677234241, -0.33329548178574503, -0.31044090020832199, -0.78023436431235949, -1.5, -0.97102599945828871]
    q41: [0.58612252093642614, 0.61022231094638646, 1.2198674961801382e-19, 6.9159565605368683e-20, 0, 0.097946288013934665]
    q42: [0.097946288013934665, 0.2995474906270536, 1.8, 1.8, 1.8, 0.58612252093642614]
properties:
  dtheta_plus: 0.73184955114257255
  step_length: 0.4499999999999999
  step_height: 0.050000000000000003
  step_duration: 1.2360175407642571
  speed: 0.36407250314728939
  max_abs_torque: 51.127521874192375
  min_normal_force_mg: 0.80511265396545817
  max_friction_ratio: 0.40177754877537813
  swing_clearance_mid: 0.22250319574157118
  cost_of_transport: 0.31395651231258648
  torque_cost: 1724.297237997652
  zero_dynamics_eigenvalue: 0.5431103710621028
  impact_friction_ratio: 0.25216839708977423
  liftoff_velocity: 0.31408191757053605
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1724.29
  max_constraint_violation: 4.58888e-06
  feasible: true
  evaluations: 598
  seconds: 0.0945706
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.05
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
  constraint.periodicity: -4.58888e-06
  constraint.eigenvalue: -0.35689
  constraint.phase_velocity: -0.943642
  constraint.torque_q31: -0.884738
  constraint.torque_q32: -0.939411
  constraint.torque_q41: -0.915023
  constraint.torque_q42: -0.977497
  constraint.normal_force: -0.605111
  constraint.friction+: -0.0790791
  constraint.friction-: -0.382557
  constraint.torso: -0.321368
  constraint.reach: -0.4
  constraint.clearance: -1.98714e-07
  constraint.corner_current_back: -4.31869
  constraint.corner_target_near: -0.0451457
  constraint.clearance_mid: -3.45006
  constraint.swing_descent: -11.4771
  constraint.impact_friction+: -0.729337
  constraint.impact_friction-: -0.240309
  constraint.liftoff: -0.282976
  constraint.speed_min: -0.213621
