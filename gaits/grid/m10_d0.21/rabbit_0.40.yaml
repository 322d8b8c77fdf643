format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23771813014266083
  theta_minus: 0.26985941519692308
bezier:
  degree: 5
  coefficients:
    q31: [-0.45571449896788541, -0.26838270202804571, -0.11033006663991453, 0.077108625023267527, 0.025739595873889479, 0.16027831372379786]
    q32: [0.16027831372379786, 0.19746398945399929, 0.22004949374945346, -0.75079594146552242, -0.83445474484302695, -0.45571449896788541]
    q41: [0.26177149730844629, 0.09702636178120827, 0, 0, 0, 0.044940962604247653]
    q42: [0.044940962604247653, 0.14855435114657428, 0.35384294415176837, 1.8, 1.156775488734912, 0.26177149730844629]
properties:
  dtheta_plus: 0.92567616077477499
  step_length: 0.40000000000000013
  step_duration: 0.89869986236245702
  speed: 0.44508741655807116
  max_abs_torque: 19.868744598348385
  min_normal_force_mg: 0.91234347029734031
  max_friction_ratio: 0.36166118695484695
  swing_clearance_mid: 0.096182051859892093
  cost_of_transport: 0.14262754488837368
  torque_cost: 190.27679075725769
  zero_dynamics_eigenvalue: 0.67550378732725735
  impact_friction_ratio: 0.3630889065280245
  liftoff_velocity: 0.42362925034141707
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.21 m) (step 0.4 m, degree 5, started from the neighbouring load's rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 190.276
  max_constraint_violation: 2.8089e-06
  feasible: true
  evaluations: 551
  seconds: 0.297404
  nlopt_status: 3
  settings.step_length: 0.4
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -2.8089e-06
  constraint.eigenvalue: -0.224496
  constraint.phase_velocity: -2.41828
  constraint.torque_q31: -0.982455
  constraint.torque_q32: -0.986191
  constraint.torque_q41: -0.994755
  constraint.torque_q42: -0.993435
  constraint.normal_force: -0.712342
  constraint.friction+: -0.217446
  constraint.friction-: -0.444593
  constraint.clearance: -4.04979e-07
  constraint.clearance_mid: -0.923641
  constraint.swing_descent: -3.35759
  constraint.impact_friction+: -0.905264
  constraint.impact_friction-: -0.222687
  constraint.liftoff: -0.333263
