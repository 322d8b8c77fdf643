format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50448347114210668
  theta_minus: 0.34304075187183181
bezier:
  degree: 5
  coefficients:
    q31: [-1.095050783707832, -1.0947530035910908, -0.40736322137716036, -0.42581229641616541, -0.92838693733961797, -0.27386893728007922]
    q32: [-0.27386893728007922, 0.32490179783458029, -0.0069165170634218611, -1.4971379687419064, -1.4999999999999998, -1.095050783707832]
    q41: [0.24253785488848389, 0.7701715088617429, 1.1895603656297306e-16, 0, 0.83665009605512419, 0.29522260806085515]
    q42: [0.29522260806085515, -0.43419105061648705, 1.7999999999999989, 1.1574777337589188, 0.33080367647232778, 0.24253785488848389]
properties:
  dtheta_plus: 1.7474070518499389
  step_length: 0.64999999999999991
  step_height: 0.050000000000000003
  step_duration: 0.89384114596433473
  speed: 0.72719856647317027
  max_abs_torque: 139.76598591919759
  min_normal_force_mg: 1.0222097159794992
  max_friction_ratio: 0.49998749320397462
  swing_clearance_mid: 0.084674789905898329
  cost_of_transport: 0.44843673979155119
  torque_cost: 3294.829576512604
  zero_dynamics_eigenvalue: 0.83744744116301362
  impact_friction_ratio: 0.43047109093611075
  liftoff_velocity: 0.40635177292954172
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3294.82
  max_constraint_violation: 3.94148e-06
  feasible: true
  evaluations: 613
  seconds: 0.105916
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.05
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
  constraint.periodicity: -3.94148e-06
  constraint.eigenvalue: -0.0625526
  constraint.phase_velocity: -7.11842
  constraint.torque_q31: -0.131772
  constraint.torque_q32: -0.832224
  constraint.torque_q41: -0.859468
  constraint.torque_q42: -0.906827
  constraint.normal_force: -0.822201
  constraint.friction+: -0.167666
  constraint.friction-: -8.37821e-06
  constraint.torso: -0.0969437
  constraint.clearance: -4.85009e-07
  constraint.corner_current_back: -1.08285
  constraint.corner_target_near: -7.15331e-06
  constraint.clearance_mid: -0.693496
  constraint.swing_descent: -3.43036
  constraint.impact_friction+: -0.854649
  constraint.impact_friction-: -0.0638631
  constraint.liftoff: -0.16326
  constraint.speed_min: -1.42409
