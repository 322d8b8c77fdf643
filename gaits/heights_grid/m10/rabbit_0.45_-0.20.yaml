format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10589515522128927
  theta_minus: 0.55191711509388397
bezier:
  degree: 5
  coefficients:
    q31: [-0.046296776407336065, 0.17404869214582544, 0.00436407322571211, 0.3276595592328661, 0.18273239869516739, 0.16519202996865914]
    q32: [0.16519202996865914, 0.038383026356748451, -0.71668347388206843, -0.35736058669594106, -0.32552994546359509, -0.046296776407336065]
    q41: [0.13176698801375672, -0.16215937649681908, 0, 0.28899549417247461, 0.74368324395313234, 1.0244139158921131]
    q42: [1.0244139158921131, 1.3659652296805569, 1.8, 1.8, 1.1500453726253126, 0.13176698801375672]
properties:
  dtheta_plus: 0.75279131683496459
  step_length: 0.45000000000000007
  step_height: -0.20000000000000001
  step_duration: 0.67743323094829433
  speed: 0.66427210748146293
  max_abs_torque: 33.753166783611228
  min_normal_force_mg: 0.19907693137707547
  max_friction_ratio: 0.27300937094674615
  swing_clearance_mid: 0.24011201970459062
  cost_of_transport: 0.31728321316036556
  torque_cost: 269.77466217911365
  zero_dynamics_eigenvalue: 0.228638163770428
  impact_friction_ratio: 0.17688981763398828
  liftoff_velocity: 0.64750028460475806
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 269.775
  max_constraint_violation: 2.53319e-06
  feasible: true
  evaluations: 683
  seconds: 0.167162
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.2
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
  constraint.periodicity: 5.43049e-07
  constraint.eigenvalue: -0.671362
  constraint.phase_velocity: -7.4011
  constraint.torque_q31: -0.993786
  constraint.torque_q32: -0.993088
  constraint.torque_q41: -0.98967
  constraint.torque_q42: -0.949366
  constraint.normal_force: 2.53319e-06
  constraint.friction+: -0.0942043
  constraint.friction-: -0.0751655
  constraint.torso: -0.782453
  constraint.clearance: 3.28766e-07
  constraint.corner_previous_front: -0.0611455
  constraint.corner_current_front: -3.81485
  constraint.clearance_mid: -3.80224
  constraint.swing_descent: -6.82672
  constraint.impact_friction+: -0.666542
  constraint.impact_friction-: -0.318171
  constraint.liftoff: -0.265491
  constraint.speed_min: -1.21424
