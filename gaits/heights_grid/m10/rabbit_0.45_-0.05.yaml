format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18855457542674328
  theta_minus: 0.38888090901262584
bezier:
  degree: 5
  coefficients:
    q31: [-0.20772887805477314, 0.026735140458539031, 0.096974186785441549, 0.088606142383741038, 0.27492774022479316, 0.31188764694832433]
    q32: [0.31188764694832433, 0.21266262686505141, -0.23713269751812779, -0.84796747695703323, -0.55129319671358101, -0.20772887805477314]
    q41: [0.15693219895322291, -0.048554148284419202, 1.4805919196684681e-17, 0, 0.013047581654618697, 0.27257011782576623]
    q42: [0.27257011782576623, 0.68696768759190852, 1.8, 1.8, 1.0780892066238785, 0.15693219895322291]
properties:
  dtheta_plus: 1.08950248221375
  step_length: 0.45000000000000007
  step_height: -0.050000000000000003
  step_duration: 0.63338963792529512
  speed: 0.71046315420315598
  max_abs_torque: 13.99357222724506
  min_normal_force_mg: 0.30996979961041382
  max_friction_ratio: 0.50002541546348922
  swing_clearance_mid: 0.21607750153956146
  cost_of_transport: 0.13054583911753612
  torque_cost: 65.742448992675392
  zero_dynamics_eigenvalue: 0.49889842625552222
  impact_friction_ratio: 0.31292318412895453
  liftoff_velocity: 0.67925308660715933
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 65.7425
  max_constraint_violation: 7.82562e-06
  feasible: true
  evaluations: 750
  seconds: 0.118073
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: 4.91858e-07
  constraint.eigenvalue: -0.401102
  constraint.phase_velocity: -10.2078
  constraint.torque_q31: -0.997241
  constraint.torque_q32: -0.997976
  constraint.torque_q41: -0.999286
  constraint.torque_q42: -0.991297
  constraint.normal_force: -0.10997
  constraint.friction+: 7.82562e-06
  constraint.friction-: -0.309978
  constraint.torso: -0.894766
  constraint.reach: -0.4
  constraint.clearance: 8.28032e-07
  constraint.corner_previous_front: -0.505966
  constraint.corner_current_front: -3.1167
  constraint.clearance_mid: -3.32155
  constraint.swing_descent: -3.41388
  constraint.impact_friction+: -0.775825
  constraint.impact_friction-: -0.17854
  constraint.liftoff: -0.386668
  constraint.speed_min: -1.36821
