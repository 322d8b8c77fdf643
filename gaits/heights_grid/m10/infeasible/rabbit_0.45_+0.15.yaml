format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40851457821676074
  theta_minus: 0.22721288608854878
bezier:
  degree: 5
  coefficients:
    q31: [-1.1544480197330629, -1.9716018224847915, -0.80746215119127229, 0.12260482382674265, 0.5579974704917362, -0.069132635164497747]
    q32: [-0.069132635164497747, -0.92468728837358583, 1.3285201338335653, -1.3943779017500915, -1.499999999997673, -1.1544480197330629]
    q41: [1.1025216336097763, 1.2977742588688816, 0.0070272562667204937, 0.50713799680117921, 4.981884913785204e-13, 0.2033457930832647]
    q42: [0.2033457930832647, 0.45793349112371329, 1.7993692126274687, 1.3470032062420567, 1.7999999999998124, 1.1025216336097763]
properties:
  dtheta_plus: 0.19287194765738555
  step_length: 0.44999999999999996
  step_height: 0.14999999999999999
  step_duration: 600762.79136495618
  speed: 7.4904772144357119e-07
  max_abs_torque: 70.566410687339527
  min_normal_force_mg: 1.009057502836725
  max_friction_ratio: 0.35601606744452174
  swing_clearance_mid: 0.21922153285976131
  cost_of_transport: 0.96467032249161477
  torque_cost: 4008512181.268074
  zero_dynamics_eigenvalue: 0.50550430271729352
  impact_friction_ratio: 0.29429325574369997
  liftoff_velocity: 0.042747207817483833
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 14421.6
  max_constraint_violation: 0.424915
  feasible: false
  evaluations: 1902
  seconds: 0.498538
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -0.424915
  constraint.eigenvalue: -0.394496
  constraint.phase_velocity: -0.917789
  constraint.torque_q31: -0.299046
  constraint.torque_q32: -0.777565
  constraint.torque_q41: -0.386217
  constraint.torque_q42: -0.968136
  constraint.normal_force: -0.741538
  constraint.friction+: -0.198703
  constraint.friction-: -0.0938485
  constraint.torso: -0.000209672
  constraint.clearance: 0.0694059
  constraint.corner_current_back: -3.53757
  constraint.corner_target_near: -2.90773
  constraint.clearance_mid: -3.38443
  constraint.swing_descent: -25.7999
  constraint.impact_friction+: -0.197339
  constraint.impact_friction-: -0.761981
  constraint.liftoff: -0.182968
  constraint.speed_min: -0.0901942
