format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50385440981097074
  theta_minus: 0.34349402881579427
bezier:
  degree: 5
  coefficients:
    q31: [-1.1341919092482038, -1.1505044148940238, -0.48467313033274384, -0.39979279669943363, -0.94244981622876678, -0.30979719093992708]
    q32: [-0.30979719093992708, 0.268536776416335, -0.096751616713810815, -1.4796998794629324, -1.5, -1.1341919092482038]
    q41: [0.24331154390921003, 0.77513642435364094, 7.0707398761032806e-21, 0, 0.82846247335990797, 0.28921898454618661]
    q42: [0.28921898454618661, -0.42853500744643619, 1.770651052856661, 1.2068021782119054, 0.28922230923125081, 0.24331154390921003]
properties:
  dtheta_plus: 1.697213785192411
  step_length: 0.64999999999999991
  step_height: 0.050000000000000003
  step_duration: 0.92369793937172961
  speed: 0.70369324461426164
  max_abs_torque: 130.79262062077709
  min_normal_force_mg: 0.92778724927706524
  max_friction_ratio: 0.49999260700017573
  swing_clearance_mid: 0.084418960514704544
  cost_of_transport: 0.39815536659146095
  torque_cost: 2833.1476040081907
  zero_dynamics_eigenvalue: 0.80880238847076857
  impact_friction_ratio: 0.42580232559714881
  liftoff_velocity: 0.40615046278787248
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2833.14
  max_constraint_violation: 4.02906e-06
  feasible: true
  evaluations: 4998
  seconds: 0.804078
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -4.02906e-06
  constraint.eigenvalue: -0.0911976
  constraint.phase_velocity: -6.46441
  constraint.torque_q31: -0.239682
  constraint.torque_q32: -0.871763
  constraint.torque_q41: -0.896816
  constraint.torque_q42: -0.922931
  constraint.normal_force: -0.727781
  constraint.friction+: -0.138619
  constraint.friction-: -3.40897e-06
  constraint.torso: -0.0575189
  constraint.reach: -0.4
  constraint.clearance: -1.18632e-07
  constraint.corner_current_back: -1.08732
  constraint.corner_target_near: -3.27008e-06
  constraint.clearance_mid: -0.688379
  constraint.swing_descent: -3.43167
  constraint.impact_friction+: -0.851798
  constraint.impact_friction-: -0.0682667
  constraint.liftoff: -0.170791
  constraint.speed_min: -1.34573
