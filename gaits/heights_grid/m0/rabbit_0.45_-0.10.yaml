format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1467511134466421
  theta_minus: 0.45049353780065166
bezier:
  degree: 5
  coefficients:
    q31: [-0.14090399599751219, 0.073119890154232897, 0.15898918668095913, 0.23044576930746019, 0.23096471324593962, 0.23645450173061316]
    q32: [0.23645450173061316, 0.13432693923632993, -0.26186675395713765, -0.69055014603385478, -0.40118214573024324, -0.14090399599751219]
    q41: [0.14897201489508563, -0.030676528121802188, 0, 7.2760527215838425e-17, 0.31368936960066846, 0.58874432193342241]
    q42: [0.58874432193342241, 0.98006670763130288, 1.8, 1.8, 0.94921178397248585, 0.14897201489508563]
properties:
  dtheta_plus: 1.0227025708875113
  step_length: 0.45000000000000001
  step_height: -0.10000000000000001
  step_duration: 0.59518788398453337
  speed: 0.75606377768888477
  max_abs_torque: 12.280612561651797
  min_normal_force_mg: 0.19855866004964204
  max_friction_ratio: 0.44639134264493002
  swing_clearance_mid: 0.22459892457848801
  cost_of_transport: 0.13281276075793721
  torque_cost: 66.851006138556897
  zero_dynamics_eigenvalue: 0.3552304159534449
  impact_friction_ratio: 0.27007590663415149
  liftoff_velocity: 0.76803106763259188
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 66.8508
  max_constraint_violation: 5.26163e-06
  feasible: true
  evaluations: 595
  seconds: 0.146375
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.1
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
  constraint.periodicity: -5.26163e-06
  constraint.eigenvalue: -0.54477
  constraint.phase_velocity: -12.6511
  constraint.torque_q31: -0.998127
  constraint.torque_q32: -0.993297
  constraint.torque_q41: -0.999207
  constraint.torque_q42: -0.99382
  constraint.normal_force: 4.96443e-06
  constraint.friction+: -0.0132237
  constraint.friction-: -0.164387
  constraint.torso: -0.865146
  constraint.clearance: -3.48276e-07
  constraint.corner_previous_front: -0.278521
  constraint.corner_current_front: -3.16772
  constraint.clearance_mid: -3.49198
  constraint.swing_descent: -5.11612
  constraint.impact_friction+: -0.743439
  constraint.impact_friction-: -0.221971
  constraint.liftoff: -0.379321
  constraint.speed_min: -1.52022
