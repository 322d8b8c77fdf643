format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16149331280090953
  theta_minus: 0.35340839871892471
bezier:
  degree: 5
  coefficients:
    q31: [-0.15916924945900884, 0.05305816826649315, 0.1424763334221826, 0.15213859234304558, 0.26622401898455617, 0.24778228423203741]
    q32: [0.24778228423203741, 0.13141313361478107, -0.25625576645172105, -0.75174208692648925, -0.42367829846520549, -0.15916924945900884]
    q41: [0.16715591240551483, -0.034798764586712244, 1.0277950721542884e-17, 4.9996119711685078e-19, 0.092330211557200448, 0.38305626806309084]
    q42: [0.38305626806309084, 0.79628771157867284, 1.8, 1.8, 0.94707019666264958, 0.16715591240551483]
properties:
  dtheta_plus: 0.98965756647973502
  step_length: 0.40000000000000002
  step_height: -0.050000000000000003
  step_duration: 0.60075772498737723
  speed: 0.66582581190846046
  max_abs_torque: 7.4606832674988448
  min_normal_force_mg: 0.20000045218012225
  max_friction_ratio: 0.50004010450186342
  swing_clearance_mid: 0.21312069532283198
  cost_of_transport: 0.10833897874954912
  torque_cost: 51.975379374970068
  zero_dynamics_eigenvalue: 0.47719461406679148
  impact_friction_ratio: 0.31508548209529946
  liftoff_velocity: 0.68865869664700474
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 51.9754
  max_constraint_violation: 7.98469e-06
  feasible: true
  evaluations: 748
  seconds: 0.119956
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.05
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
  constraint.periodicity: 4.83342e-07
  constraint.eigenvalue: -0.422805
  constraint.phase_velocity: -9.32295
  constraint.torque_q31: -0.998199
  constraint.torque_q32: -0.997797
  constraint.torque_q41: -0.999204
  constraint.torque_q42: -0.997533
  constraint.normal_force: -7.00399e-07
  constraint.friction+: 7.98469e-06
  constraint.friction-: -0.200009
  constraint.torso: -0.851738
  constraint.reach: -0.4
  constraint.clearance: 7.02531e-07
  constraint.corner_previous_front: -0.53513
  constraint.corner_current_front: -2.90518
  constraint.clearance_mid: -3.26241
  constraint.swing_descent: -4.37145
  constraint.impact_friction+: -0.777408
  constraint.impact_friction-: -0.176367
  constraint.liftoff: -0.432724
  constraint.speed_min: -1.21942
