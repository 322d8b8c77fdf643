format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.65892124553339571
  theta_minus: 0.26178078443902841
bezier:
  degree: 5
  coefficients:
    q31: [-1.4438158150016942, -2.0963436886818307, -1.0813147777529362, 0.13557426082444815, -0.44834648703197594, -0.12019649158369944]
    q32: [-0.12019649158369944, 0.19981588676677248, 0.35149932819909852, -1.4999999999183233, -1.4999999989060568, -1.4438158150016942]
    q41: [0.88051970124918488, 1.5981989257106859, 0, 0, 0.87547805118186528, 0.074685114358043619]
    q42: [0.074685114358043619, -1.0701439923457183, 1.8, 1.8, 1.3129979546484623, 0.88051970124918488]
properties:
  dtheta_plus: 0
  step_length: 0.6499999999999998
  step_height: 0.20000000000000001
  step_duration: 920702.02997242531
  speed: 7.0598302039093696e-07
  max_abs_torque: 87.36618220158951
  min_normal_force_mg: 1.1580608134249788
  max_friction_ratio: 0.4427465627893874
  swing_clearance_mid: 0.13920915365088993
  cost_of_transport: 0.59188472821392235
  torque_cost: 4118521309.7781949
  zero_dynamics_eigenvalue: 0.42425945892614209
  impact_friction_ratio: 0.44597728527241165
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7.20733e+08
  max_constraint_violation: 11.0771
  feasible: false
  evaluations: 1108
  seconds: 0.208307
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.65
  settings.step_height: 0.2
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
  constraint.periodicity: -0.749453
  constraint.eigenvalue: -0.475741
  constraint.phase_velocity: 11.0771
  constraint.torque_q31: 0.0237137
  constraint.torque_q32: -0.782169
  constraint.torque_q41: -0.229001
  constraint.torque_q42: -0.921864
  constraint.normal_force: -0.878289
  constraint.friction+: -0.313732
  constraint.friction-: 0.335326
  constraint.torso: 3.64652e-05
  constraint.reach: -0.4
  constraint.clearance: 0.208285
  constraint.corner_current_back: -2.95718
  constraint.corner_target_near: 0.00328383
  constraint.clearance_mid: -1.78418
  constraint.swing_descent: -5.92527
  constraint.impact_friction+: -0.863953
  constraint.impact_friction-: -0.0493385
  constraint.liftoff: -0.0550321
  constraint.speed_min: 0.999993
