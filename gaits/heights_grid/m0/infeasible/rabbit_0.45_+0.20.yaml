format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58767132986337511
  theta_minus: 0.066850447169320204
bezier:
  degree: 5
  coefficients:
    q31: [-1.2050281165473256, -2.6033756434926225, -0.19142349918332846, 0.24904968861938562, 0.82715338843370789, -0.16891548384862673]
    q32: [-0.16891548384862673, -1.7560171380345606, -0.11197901256072802, -1.4999999953883674, -1.5, -1.2050281165473256]
    q41: [0.92704478506983679, 0.89108529646955215, 1.444664734248733e-11, 0.30818965367329604, 0, 0.1638630737378296]
    q42: [0.1638630737378296, 0.42387531463799272, 1.8, 1.3358823726031135, 1.7999999999998264, 0.92704478506983679]
properties:
  dtheta_plus: 0.46580260810924429
  step_length: 0.45000000000000001
  step_height: 0.20000000000000001
  step_duration: 73088.826968324298
  speed: 6.1568918077591244e-06
  max_abs_torque: 2391623038.2679586
  min_normal_force_mg: -7767189.4848091789
  max_friction_ratio: 43.445668560448496
  swing_clearance_mid: 0.21102797866363338
  cost_of_transport: 747295.42711444851
  torque_cost: 747589613288589.25
  zero_dynamics_eigenvalue: 82915.213716056736
  impact_friction_ratio: 0.096667036055957473
  liftoff_velocity: 0.25114942328389778
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.30315e+17
  max_constraint_violation: 1.81341e+13
  feasible: false
  evaluations: 272
  seconds: 0.110674
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -43608.4
  constraint.eigenvalue: 82914.3
  constraint.phase_velocity: 2.60399e+09
  constraint.torque_q31: 1.81341e+13
  constraint.torque_q32: 5.56105e+12
  constraint.torque_q41: 3.19465e+12
  constraint.torque_q42: 2.87627e+11
  constraint.normal_force: 2.48887e+06
  constraint.friction+: 930689
  constraint.friction-: 3.05465e+06
  constraint.torso: 0.169572
  constraint.clearance: 0.190715
  constraint.corner_current_back: -2.632
  constraint.corner_target_near: -5.29181
  constraint.clearance_mid: -3.22056
  constraint.swing_descent: -37.2509
  constraint.impact_friction+: -0.401462
  constraint.impact_friction-: -0.593899
  constraint.liftoff: -0.392627
  constraint.speed_min: 0.999997
