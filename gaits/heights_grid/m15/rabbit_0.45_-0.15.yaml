format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12312656967929411
  theta_minus: 0.50105691761999671
bezier:
  degree: 5
  coefficients:
    q31: [-0.086297613309961843, 0.13324889341911894, -0.054851496583919745, 0.25432453224054696, 0.1794468429854266, 0.18344614382292362]
    q32: [0.18344614382292362, 0.068964904523003107, -0.75807423926487938, -0.56449748404988465, -0.38657811169449213, -0.086297613309961843]
    q41: [0.11782359127892077, -0.10236060406430485, 0, 0.12365897536452071, 0.54569329192478622, 0.82670305161173163]
    q42: [0.82670305161173163, 1.2082163436879609, 1.8, 1.8, 1.0681826865404698, 0.11782359127892077]
properties:
  dtheta_plus: 0.87407718627066333
  step_length: 0.44999999999999996
  step_height: -0.14999999999999999
  step_duration: 0.6365223450598323
  speed: 0.70696654012625515
  max_abs_torque: 24.415219481589126
  min_normal_force_mg: 0.19582323377620342
  max_friction_ratio: 0.27874497653799091
  swing_clearance_mid: 0.22757447899070543
  cost_of_transport: 0.25051621074499292
  torque_cost: 183.0339833850079
  zero_dynamics_eigenvalue: 0.28932436183918292
  impact_friction_ratio: 0.1913780154476169
  liftoff_velocity: 0.72405297493975229
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 183.033
  max_constraint_violation: 8.67848e-06
  feasible: true
  evaluations: 681
  seconds: 0.110555
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.15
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
  constraint.periodicity: -8.67848e-06
  constraint.eigenvalue: -0.610676
  constraint.phase_velocity: -8.71324
  constraint.torque_q31: -0.996899
  constraint.torque_q32: -0.986612
  constraint.torque_q41: -0.981464
  constraint.torque_q42: -0.973506
  constraint.normal_force: 4.89658e-06
  constraint.friction+: -0.0774641
  constraint.friction-: -0.116501
  constraint.torso: -0.840432
  constraint.reach: -0.4
  constraint.clearance: -1.31726e-07
  constraint.corner_previous_front: -0.0739805
  constraint.corner_current_front: -3.67116
  constraint.clearance_mid: -3.55149
  constraint.swing_descent: -5.94201
  constraint.impact_friction+: -0.679054
  constraint.impact_friction-: -0.303121
  constraint.liftoff: -0.323333
  constraint.speed_min: -1.35657
