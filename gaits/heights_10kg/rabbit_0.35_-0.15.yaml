format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.094163653748458628
  theta_minus: 0.40300090986879883
bezier:
  degree: 5
  coefficients:
    q31: [-0.054314638528420167, 0.15935294504366404, -0.047371408739507306, 0.18107779549884034, 0.05565608420306746, 0.0032924875401506848]
    q32: [0.0032924875401506848, -0.11447579432314774, -0.82668675677213621, -0.52434017674593192, -0.30717517295614372, -0.054314638528420167]
    q41: [0.12627624391001849, -0.12948504189751917, 1.0058172141509994e-17, 0.2578285554541514, 0.69700614272231987, 1.0053911190073916]
    q42: [1.0053911190073916, 1.3704814654754802, 1.8, 1.8, 0.9561893268317061, 0.12627624391001849]
properties:
  dtheta_plus: 0.67529617222809768
  step_length: 0.34999999999999987
  step_height: -0.14999999999999999
  step_duration: 0.63611964532723975
  speed: 0.5502109588518509
  max_abs_torque: 15.379946027992149
  min_normal_force_mg: 0.19940473374987172
  max_friction_ratio: 0.22652557763929593
  swing_clearance_mid: 0.22563721281495669
  cost_of_transport: 0.30141938138390451
  torque_cost: 208.65884171062314
  zero_dynamics_eigenvalue: 0.27152237018862357
  impact_friction_ratio: 0.15265206745931209
  liftoff_velocity: 0.68032756729522004
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:26Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 208.659
  max_constraint_violation: 2.18863e-06
  feasible: true
  evaluations: 901
  seconds: 0.213582
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: 3.28606e-07
  constraint.eigenvalue: -0.628478
  constraint.phase_velocity: -4.71228
  constraint.torque_q31: -0.997068
  constraint.torque_q32: -0.991084
  constraint.torque_q41: -0.993365
  constraint.torque_q42: -0.989511
  constraint.normal_force: 2.18863e-06
  constraint.friction+: -0.0875509
  constraint.friction-: -0.101537
  constraint.clearance: -1.26115e-09
  constraint.corner_previous_front: -0.135924
  constraint.corner_current_front: -3.3951
  constraint.clearance_mid: -3.51274
  constraint.swing_descent: -8.10274
  constraint.impact_friction+: -0.645178
  constraint.impact_friction-: -0.34337
  constraint.liftoff: -0.362363
