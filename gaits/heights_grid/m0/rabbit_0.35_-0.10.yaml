format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11438670616761439
  theta_minus: 0.35757433823638551
bezier:
  degree: 5
  coefficients:
    q31: [-0.067963243426456321, 0.1182336155949307, 0.10734454180352927, 0.28489191956237098, 0.13979672995930315, 0.081466438526567347]
    q32: [0.081466438526567347, -0.050893164586412937, -0.48500956317703747, -0.55568218965061511, -0.27554282642512051, -0.067963243426456321]
    q41: [0.13633837512492017, -0.060114260166211297, 0, 2.0855641256828443e-16, 0.46709050431037274, 0.78140110002687269]
    q42: [0.78140110002687269, 1.1766675147887193, 1.7999999999999998, 1.8, 0.81971150723049313, 0.13633837512492017]
properties:
  dtheta_plus: 0.76443103008824398
  step_length: 0.34999999999999998
  step_height: -0.10000000000000001
  step_duration: 0.60060940904719118
  speed: 0.58274145347679651
  max_abs_torque: 16.330411472910914
  min_normal_force_mg: 0.19998645172698573
  max_friction_ratio: 0.31880101124996429
  swing_clearance_mid: 0.22001769281710118
  cost_of_transport: 0.15977064620125564
  torque_cost: 81.113386071967113
  zero_dynamics_eigenvalue: 0.34386379770608916
  impact_friction_ratio: 0.21137614538465233
  liftoff_velocity: 0.71981365851168078
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 81.1127
  max_constraint_violation: 8.37035e-06
  feasible: true
  evaluations: 884
  seconds: 0.14277
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.1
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
  constraint.periodicity: -8.37035e-06
  constraint.eigenvalue: -0.556136
  constraint.phase_velocity: -6.96685
  constraint.torque_q31: -0.998261
  constraint.torque_q32: -0.997414
  constraint.torque_q41: -0.988148
  constraint.torque_q42: -0.996535
  constraint.normal_force: 2.40283e-06
  constraint.friction+: -0.058027
  constraint.friction-: -0.141971
  constraint.torso: -0.809012
  constraint.reach: -0.4
  constraint.clearance: -4.20187e-07
  constraint.corner_previous_front: -0.303
  constraint.corner_current_front: -2.84867
  constraint.clearance_mid: -3.40035
  constraint.swing_descent: -6.96331
  constraint.impact_friction+: -0.695998
  constraint.impact_friction-: -0.282384
  constraint.liftoff: -0.439832
  constraint.speed_min: -0.942486
