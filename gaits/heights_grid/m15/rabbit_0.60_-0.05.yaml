format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29930014992937781
  theta_minus: 0.47369049557329607
bezier:
  degree: 5
  coefficients:
    q31: [-0.46458641158729586, -0.36075758539709879, 0.025309230503532832, 0.025565606477260101, 0.15321568219844564, 0.37849818300057081]
    q32: [0.37849818300057081, 0.30077842560037404, 0.37924054448603728, -0.93518592314681903, -0.89728103923302438, -0.46458641158729586]
    q41: [0.16413491839891201, 0.085774868915816954, 5.050173791322196e-17, 3.5130936611465182e-19, 8.4245989017209494e-17, 0.023947020228526433]
    q42: [0.023947020228526433, 0.23873271974201288, 0.95575616252238071, 1.8, 1.2250812916920302, 0.16413491839891201]
properties:
  dtheta_plus: 1.0092355951631959
  step_length: 0.59999999999999998
  step_height: -0.050000000000000003
  step_duration: 1.0095425121281933
  speed: 0.59432861201174558
  max_abs_torque: 24.016712939436037
  min_normal_force_mg: 0.64225715313350917
  max_friction_ratio: 0.50000998156631371
  swing_clearance_mid: 0.16148692518539443
  cost_of_transport: 0.15206245191842593
  torque_cost: 262.7423266730305
  zero_dynamics_eigenvalue: 0.45519583799133767
  impact_friction_ratio: 0.40343145155939392
  liftoff_velocity: 0.54422618499681663
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 262.742
  max_constraint_violation: 6.40828e-06
  feasible: true
  evaluations: 750
  seconds: 0.137989
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.05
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
  constraint.periodicity: 1.64138e-07
  constraint.eigenvalue: -0.444804
  constraint.phase_velocity: -4.32472
  constraint.torque_q31: -0.974423
  constraint.torque_q32: -0.99085
  constraint.torque_q41: -0.999147
  constraint.torque_q42: -0.98637
  constraint.normal_force: -0.442257
  constraint.friction+: 6.40828e-06
  constraint.friction-: -0.389244
  constraint.torso: -0.793316
  constraint.clearance: 1.23825e-06
  constraint.corner_previous_front: -0.708793
  constraint.corner_current_front: -2.32391
  constraint.clearance_mid: -2.22974
  constraint.swing_descent: -2.06217
  constraint.impact_friction+: -0.83782
  constraint.impact_friction-: -0.0895553
  constraint.liftoff: -0.272406
  constraint.speed_min: -0.981094
