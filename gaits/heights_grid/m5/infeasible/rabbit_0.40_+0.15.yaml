format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33228013938530154
  theta_minus: 0.23410867636780602
bezier:
  degree: 5
  coefficients:
    q31: [-1.080386728498534, -1.7459209422919417, -1.2062517326920277, 0.6913768058229306, 0.66081612829819913, -0.015749673711330348]
    q32: [-0.015749673711330348, -0.74436992112495148, 1.5, -1.5, -1.5, -1.080386728498534]
    q41: [1.2000012, 1.3113109796424014, 0, 7.5016165154706549e-13, 0, 0.20350472193180758]
    q42: [0.20350472193180758, 0.40562541271134828, 1.8, 1.7999999999989764, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.35649326366883977
  step_length: 0.39999999999999986
  step_height: 0.14999999999999999
  step_duration: 438951.98425131367
  speed: 9.1126140067973221e-07
  max_abs_torque: 162.84075642003461
  min_normal_force_mg: 0.89860963240523528
  max_friction_ratio: 0.73795798347921304
  swing_clearance_mid: 0.30099296467133652
  cost_of_transport: 1.9060659112631351
  torque_cost: 8098768846.9049282
  zero_dynamics_eigenvalue: 0.53982756792412201
  impact_friction_ratio: 0.50000200674767137
  liftoff_velocity: 0.082674269492258159
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 17965.9
  max_constraint_violation: 0.22037
  feasible: false
  evaluations: 1410
  seconds: 0.359365
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.15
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
  constraint.periodicity: -0.22037
  constraint.eigenvalue: -0.360172
  constraint.phase_velocity: -1.87011
  constraint.torque_q31: 0.0848945
  constraint.torque_q32: -0.537421
  constraint.torque_q41: -0.0299674
  constraint.torque_q42: -0.937585
  constraint.normal_force: -0.745911
  constraint.friction+: -0.0032123
  constraint.friction-: 0.00110729
  constraint.torso: 0.00556071
  constraint.clearance: 0.0272068
  constraint.corner_current_back: -4.62885
  constraint.corner_target_near: -3.30596
  constraint.clearance_mid: -5.01986
  constraint.swing_descent: -28.222
  constraint.impact_friction+: 1.79489e-06
  constraint.impact_friction-: -0.894428
  constraint.liftoff: -0.227777
  constraint.speed_min: 0.0259904
