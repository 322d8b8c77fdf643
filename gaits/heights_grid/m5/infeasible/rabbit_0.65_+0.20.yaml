format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59564311546449566
  theta_minus: 0.35830239469505537
bezier:
  degree: 5
  coefficients:
    q31: [-1.6457312566699658, -2.2318934499578029, -0.16322182345008029, -0.062551793030493547, -0.52295672064960996, -0.17564170225393877]
    q32: [-0.17564170225393877, 0.11749264693007128, 1.5, -1.5, -1.499999999999976, -1.6457312566699658]
    q41: [1.2, 1.546418896559473, 0, 0, 1.6172104014398476, 0.16771191148704778]
    q42: [0.16771191148704778, -1.2814849815063158, 1.8, 1.8, 1.6961745094181908, 1.2]
properties:
  dtheta_plus: 0.60681825306221748
  step_length: 0.64999999999999991
  step_height: 0.20000000000000001
  step_duration: 820393.53515851742
  speed: 7.923026841921739e-07
  max_abs_torque: 80.84316608828064
  min_normal_force_mg: 0.64603804595480341
  max_friction_ratio: 0.41385207535861379
  swing_clearance_mid: 0.19744450362731214
  cost_of_transport: 0.72207196174032073
  torque_cost: 3085982347.1001906
  zero_dynamics_eigenvalue: 0.47758873007957359
  impact_friction_ratio: 0.26977143145657106
  liftoff_velocity: 0.027358070697785272
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.69628e+09
  max_constraint_violation: 18.9514
  feasible: false
  evaluations: 676
  seconds: 0.178283
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.65
  settings.step_height: 0.2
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
  constraint.periodicity: -0.357283
  constraint.eigenvalue: -0.422411
  constraint.phase_velocity: 18.9514
  constraint.torque_q31: -0.545577
  constraint.torque_q32: -0.686919
  constraint.torque_q41: 0.0036982
  constraint.torque_q42: -0.911985
  constraint.normal_force: -0.0148124
  constraint.friction+: -0.220966
  constraint.friction-: 0.0923626
  constraint.torso: 0.0202528
  constraint.clearance: 0.0937244
  constraint.corner_current_back: -3.30723
  constraint.corner_target_near: 3.29579e-06
  constraint.clearance_mid: -2.94889
  constraint.swing_descent: -7.66038
  constraint.impact_friction+: -0.743202
  constraint.impact_friction-: -0.222282
  constraint.liftoff: -0.0447079
  constraint.speed_min: 0.999995
