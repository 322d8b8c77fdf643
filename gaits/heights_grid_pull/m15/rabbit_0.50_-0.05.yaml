format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24974110767232968
  theta_minus: 0.39493343860966268
bezier:
  degree: 5
  coefficients:
    q31: [-0.16278164776022119, 0.013483056548369288, -0.063570724839028231, 0.11279021020074033, 0.12194450702898915, 0.29529405893044774]
    q32: [0.29529405893044774, 0.41129375144852232, -0.45441851230887986, -0.95324204997756279, -0.35285827081591431, -0.16278164776022119]
    q41: [0.0061106529855593202, 0.0027146107687627723, 0, 2.7751573384953137e-16, 0.31855839969919314, 0.3793083321682062]
    q42: [0.3793083321682062, 0.44322720541090727, 1.3834213065810916, 1.047549674837049, 3.3913804780072768e-15, 0.0061106529855593202]
properties:
  dtheta_plus: 1.0629612652453975
  step_length: 0.49999999999999989
  step_height: -0.050000000000000003
  step_duration: 1.3026347171150452
  speed: 0.38383745913616796
  max_abs_torque: 38.00274208965962
  min_normal_force_mg: 1.0571876584857254
  max_friction_ratio: 0.42079249688465187
  swing_clearance_mid: 0.067205185999401673
  cost_of_transport: 0.17535977971282329
  torque_cost: 793.31520804091576
  zero_dynamics_eigenvalue: 0.54394980226286194
  impact_friction_ratio: 0.23781683100193796
  liftoff_velocity: 0.50188469296404492
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 793.314
  max_constraint_violation: 2.97025e-06
  feasible: true
  evaluations: 665
  seconds: 0.163493
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -1.8206e-06
  constraint.eigenvalue: -0.35605
  constraint.phase_velocity: -0.120565
  constraint.torque_q31: -0.962189
  constraint.torque_q32: -0.935812
  constraint.torque_q41: -0.942933
  constraint.torque_q42: -0.991946
  constraint.normal_force: -0.857187
  constraint.friction+: -0.0981908
  constraint.friction-: -0.389466
  constraint.torso: -0.840985
  constraint.contact_pull: 2.97025e-06
  constraint.reach: -0.4
  constraint.clearance: -3.6292e-10
  constraint.corner_previous_front: 2.75854e-09
  constraint.corner_current_front: -1.01493
  constraint.clearance_mid: -0.344104
  constraint.swing_descent: -4.16495
  constraint.touchdown_forward: 1.91041e-09
  constraint.impact_friction+: -0.717798
  constraint.impact_friction-: -0.255069
  constraint.liftoff: -0.313839
  constraint.speed_min: -0.279478
