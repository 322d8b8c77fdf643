format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.071453210421392452
  theta_minus: 0.35946611764010705
bezier:
  degree: 5
  coefficients:
    q31: [-0.00019359412292746514, 0.17862843698873501, 0.016293785014617996, 0.22860730822272535, 0.056144774127792313, -0.039464938878914113]
    q32: [-0.039464938878914113, -0.1791490864840227, -0.69989585918816111, -0.37695475094343972, -0.20524697471641351, -0.00019359412292746514]
    q41: [0.11718088779344908, -0.11994787152920618, 0, 0.25988186956093134, 0.7289258655031623, 1.0575622334284216]
    q42: [1.0575622334284216, 1.4229706435964327, 1.7351166013639971, 1.7005331787611986, 0.90135253595608922, 0.11718088779344908]
properties:
  dtheta_plus: 0.59710154582933994
  step_length: 0.30000000000000004
  step_height: -0.14999999999999999
  step_duration: 0.58017094564827543
  speed: 0.51708897567213397
  max_abs_torque: 15.45325712359617
  min_normal_force_mg: 0.19933739135289186
  max_friction_ratio: 0.20133629143270843
  swing_clearance_mid: 0.21530891427496462
  cost_of_transport: 0.35613200033929859
  torque_cost: 244.35325331532493
  zero_dynamics_eigenvalue: 0.2930712639757253
  impact_friction_ratio: 0.1327328457763482
  liftoff_velocity: 0.66670710844385284
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.3 m, height -0.15 m, degree 5, started from rabbit_0.30_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 244.353
  max_constraint_violation: 2.52604e-06
  feasible: true
  evaluations: 4409
  seconds: 1.09741
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.15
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
  constraint.periodicity: 3.43045e-07
  constraint.eigenvalue: -0.606929
  constraint.phase_velocity: -4.46772
  constraint.torque_q31: -0.996246
  constraint.torque_q32: -0.994948
  constraint.torque_q41: -0.991394
  constraint.torque_q42: -0.989387
  constraint.normal_force: 2.52604e-06
  constraint.friction+: -0.096452
  constraint.friction-: -0.0914157
  constraint.torso: -0.771122
  constraint.clearance: -3.67322e-10
  constraint.corner_previous_front: -0.201765
  constraint.corner_current_front: -2.52406
  constraint.clearance_mid: -3.30618
  constraint.swing_descent: -9.63682
  constraint.impact_friction+: -0.627232
  constraint.impact_friction-: -0.364074
  constraint.liftoff: -0.409158
  constraint.speed_min: -0.72363
