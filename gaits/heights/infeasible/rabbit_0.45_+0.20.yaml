format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.49552711546893691
  theta_minus: 0.17249573778922198
bezier:
  degree: 5
  coefficients:
    q31: [-1.6955271154671241, -3.9235571214265055, -0.089932183291680318, -1.341562874550225, 1.4999999999978852, -0.56350417444555756]
    q32: [-0.56350417444555756, -2.9308934010021619, 1.4999999999973108, -1.5, -1.4999999999931373, -1.6955271154671241]
    q41: [1.2, 1.2683573727365165, 2.3577823721199209e-12, 0, 0, 0.27199982447318466]
    q42: [0.27199982447318466, 0.54614483780244383, 1.8, 1.8, 1.8, 1.2]
properties:
  dtheta_plus: 0.17115868310574803
  step_length: 0.44999999999999973
  step_height: 0.20000000000000001
  step_duration: 625715.13231838308
  speed: 7.1917710913059057e-07
  max_abs_torque: 299.07130605418575
  min_normal_force_mg: 0.1377617652108413
  max_friction_ratio: 7.5833665739518814
  swing_clearance_mid: 0.3153565571288286
  cost_of_transport: 3.0972444844031508
  torque_cost: 27531621456.149887
  zero_dynamics_eigenvalue: 0.40122582239810778
  impact_friction_ratio: 0.41659910120575322
  liftoff_velocity: 0.072030300314809143
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.61891e+10
  max_constraint_violation: 268.297
  feasible: false
  evaluations: 529
  seconds: 0.0938674
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.45
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -0.458
  constraint.eigenvalue: -0.498774
  constraint.phase_velocity: 268.297
  constraint.torque_q31: 2.9452
  constraint.torque_q32: 0.184688
  constraint.torque_q41: -0.0405149
  constraint.torque_q42: -0.950388
  constraint.normal_force: 0.0557186
  constraint.friction+: -0.383276
  constraint.friction-: 1.06167
  constraint.clearance: 0.0910191
  constraint.corner_current_back: -4.79426
  constraint.corner_target_near: -3.53377
  constraint.clearance_mid: -5.30713
  constraint.swing_descent: -47.1604
  constraint.impact_friction+: -0.169297
  constraint.impact_friction-: -0.938422
  constraint.liftoff: -0.386291
