format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12238269554881197
  theta_minus: 0.70405128697735986
bezier:
  degree: 5
  coefficients:
    q31: [0.0079933422087520023, 0.22917627964628812, 0.3382934662388894, 0.59825622159002811, 0.58700659397518251, 0.66538412743480913]
    q32: [0.66538412743480913, 0.61152227354791255, 0.049620282557794403, -0.26842037570667626, -0.26104802311441488, 0.0079933422087520023]
    q41: [0.14836287031806938, 0.017577948700924356, 0, 7.5803622780769547e-16, 0.31209982660732677, 0.48644926491829876]
    q42: [0.48644926491829876, 0.78905380895298871, 1.8, 1.7999999999999996, 1.2196190134930243, 0.14836287031806938]
properties:
  dtheta_plus: 1.3443380851238496
  step_length: 0.59999999999999998
  step_height: -0.20000000000000001
  step_duration: 0.55109527143964021
  speed: 1.0887409692930312
  max_abs_torque: 33.31677773149719
  min_normal_force_mg: 0.1973761787725912
  max_friction_ratio: 0.45791374113952177
  swing_clearance_mid: 0.25761152499553469
  cost_of_transport: 0.18280518195217549
  torque_cost: 132.63209191925003
  zero_dynamics_eigenvalue: 0.30458672401789522
  impact_friction_ratio: 0.27542663475044865
  liftoff_velocity: 0.78009330020339618
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 132.632
  max_constraint_violation: 7.22888e-06
  feasible: true
  evaluations: 580
  seconds: 0.139068
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.2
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
  constraint.periodicity: -7.22888e-06
  constraint.eigenvalue: -0.595413
  constraint.phase_velocity: -30.1521
  constraint.torque_q31: -0.996355
  constraint.torque_q32: -0.996355
  constraint.torque_q41: -0.993309
  constraint.torque_q42: -0.950666
  constraint.normal_force: 4.06595e-06
  constraint.friction+: -0.0118687
  constraint.friction-: -0.136543
  constraint.torso: -0.657598
  constraint.clearance: -3.18123e-07
  constraint.corner_previous_front: -0.0587363
  constraint.corner_current_front: -3.66519
  constraint.clearance_mid: -4.15223
  constraint.swing_descent: -5.13521
  constraint.impact_friction+: -0.747589
  constraint.impact_friction-: -0.216511
  constraint.liftoff: -0.274516
  constraint.speed_min: -2.62916
