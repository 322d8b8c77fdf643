format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28631145677037539
  theta_minus: 0.19072093475104138
bezier:
  degree: 5
  coefficients:
    q31: [-1.0625832855920119, -1.7562506424130195, -0.42591427167845758, -0.19601856244161492, 0.32892620812652534, -0.23364084910956426]
    q32: [-0.23364084910956426, -1.081635033679204, 1.3679186392111702, -1.5, -1.4999985, -1.0625832855920119]
    q41: [0.9730104262503807, 1.0371741049564138, 3.3881317890172014e-21, 0, 1.6601845766184287e-18, 0.26919033632831896]
    q42: [0.26919033632831896, 0.61461804185440438, 1.8, 1.8, 1.8, 0.9730104262503807]
properties:
  dtheta_plus: 0.31038159290316192
  step_length: 0.3500000000000002
  step_height: 0.10000000000000001
  step_duration: 1.1666344300652778
  speed: 0.30000828964084003
  max_abs_torque: 82.353177348380513
  min_normal_force_mg: 1.0743642142216165
  max_friction_ratio: 0.25564797192235134
  swing_clearance_mid: 0.31969569218935712
  cost_of_transport: 0.94514750786787882
  torque_cost: 8935.6480814357437
  zero_dynamics_eigenvalue: 0.5769786714841576
  impact_friction_ratio: 0.35024083460805
  liftoff_velocity: 0.12371449969879865
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8935.39
  max_constraint_violation: 6.87819e-06
  feasible: true
  evaluations: 4184
  seconds: 1.016
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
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
  constraint.periodicity: 3.31963e-06
  constraint.eigenvalue: -0.323021
  constraint.phase_velocity: -1.4084
  constraint.torque_q31: -0.830661
  constraint.torque_q32: -0.924383
  constraint.torque_q41: -0.698577
  constraint.torque_q42: -0.987903
  constraint.normal_force: -0.874365
  constraint.friction+: -0.444862
  constraint.friction-: -0.361697
  constraint.torso: 2.0848e-06
  constraint.clearance: 1.92691e-07
  constraint.corner_current_back: -4.69395
  constraint.corner_target_near: -2.67392
  constraint.clearance_mid: -5.39391
  constraint.swing_descent: -28.9974
  constraint.impact_friction+: -0.141341
  constraint.impact_friction-: -0.802447
  constraint.liftoff: -0.305835
  constraint.speed_min: 6.87819e-06
