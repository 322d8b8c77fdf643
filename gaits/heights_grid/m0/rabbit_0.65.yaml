format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.39138094974105331
  theta_minus: 0.45830938002907529
bezier:
  degree: 5
  coefficients:
    q31: [-1.152490016514111, -1.5206190841541296, -0.42907345716750706, 0.14626087173425037, -0.17159640891277006, -0.064076424916861829]
    q32: [-0.064076424916861829, -0.27272991311080474, -0.4674347897599877, -0.7100275050717374, -1.4747079200399964, -1.152490016514111]
    q41: [0.48994972079000615, 0.98360018667050064, 0, 1.5092644812413937e-17, 1.6940658945086007e-21, 0.012503197135764997]
    q42: [0.012503197135764997, 0.17421596611754403, 1.7780830770318037, 1.5690754839795034, 1.4984883925262296, 0.48994972079000615]
properties:
  dtheta_plus: 0.96300130841722142
  step_length: 0.65000000000000002
  step_duration: 1.0868843366550245
  speed: 0.59803971598342121
  max_abs_torque: 50.571634283632129
  min_normal_force_mg: 0.36947830386548386
  max_friction_ratio: 0.50000001021897034
  swing_clearance_mid: 0.197901517849667
  cost_of_transport: 0.20520066076097154
  torque_cost: 969.39605533140991
  zero_dynamics_eigenvalue: 0.36965608850976833
  impact_friction_ratio: 0.42957371963232199
  liftoff_velocity: 0.36411934478063757
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 969.392
  max_constraint_violation: 2.66904e-06
  feasible: true
  evaluations: 6555
  seconds: 1.60224
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -2.66904e-06
  constraint.eigenvalue: -0.530344
  constraint.phase_velocity: -4.95725
  constraint.torque_q31: -0.88704
  constraint.torque_q32: -0.931065
  constraint.torque_q41: -0.982214
  constraint.torque_q42: -0.995539
  constraint.normal_force: -0.169478
  constraint.friction+: -6.48464e-09
  constraint.friction-: -0.318942
  constraint.torso: 3.3851e-09
  constraint.clearance: -0.102446
  constraint.clearance_mid: -2.95803
  constraint.swing_descent: -5.67001
  constraint.impact_friction+: -0.854103
  constraint.impact_friction-: -0.0647085
  constraint.liftoff: -0.204808
  constraint.speed_min: -0.993485
