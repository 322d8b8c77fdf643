format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25293949237031799
  theta_minus: 0.51056777785795515
bezier:
  degree: 5
  coefficients:
    q31: [-0.12879681531111778, -0.22570551990294604, -0.098932824356917359, 0.51790222098075167, 0.15841302099173199, 0.17775677650741803]
    q32: [0.17775677650741803, -0.049282561892472265, -0.76177004191319897, -0.67718544649671297, -0.20781215037393674, -0.12879681531111778]
    q41: [0.011819613676988827, -0.05674199000012458, 0, 0.24119810410035142, 0.75859931193753027, 0.92572697049646335]
    q42: [0.92572697049646335, 1.0488097556893705, 1.6799150303858053, 1.7150334102917282, 2.4794738861277005e-20, 0.011819613676988827]
properties:
  dtheta_plus: 0.66871800119158187
  step_length: 0.55000000000000004
  step_height: -0.14999999999999999
  step_duration: 1.5123914114171764
  speed: 0.3636624724578581
  max_abs_torque: 84.789337538492575
  min_normal_force_mg: 1.1722258586826124
  max_friction_ratio: 0.50000487832124474
  swing_clearance_mid: 0.14148826366056444
  cost_of_transport: 0.37676895870112426
  torque_cost: 3702.1072736193569
  zero_dynamics_eigenvalue: 0.42758899274007167
  impact_friction_ratio: 0.2277026084861706
  liftoff_velocity: 0.39991818159046189
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3702.11
  max_constraint_violation: 5.98604e-06
  feasible: true
  evaluations: 1938
  seconds: 0.377363
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: 2.38591e-07
  constraint.eigenvalue: -0.472411
  constraint.phase_velocity: -2.48851e-05
  constraint.torque_q31: -0.857811
  constraint.torque_q32: -0.986978
  constraint.torque_q41: -0.681829
  constraint.torque_q42: -0.966038
  constraint.normal_force: -0.972992
  constraint.friction+: 5.98604e-06
  constraint.friction-: -0.505892
  constraint.torso: -0.665632
  constraint.contact_pull: 6.96026e-07
  constraint.reach: -0.369594
  constraint.clearance: 1.47906e-06
  constraint.corner_previous_front: -1.26989e-07
  constraint.corner_current_front: -2.70799
  constraint.clearance_mid: -1.82977
  constraint.swing_descent: -5.96796
  constraint.touchdown_forward: -1.5436
  constraint.impact_friction+: -0.709541
  constraint.impact_friction-: -0.265501
  constraint.liftoff: -0.22658
  constraint.speed_min: -0.212205
