format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25699886484943923
  theta_minus: 0.44955166632142046
bezier:
  degree: 5
  coefficients:
    q31: [-0.36984530523464876, -0.17072623444597859, -0.010829039099022013, 0.1271753104445098, 0.23213832195487669, 0.40712239864483168]
    q32: [0.40712239864483168, 0.4142467088127354, -0.0057144895558331214, -0.7706321369628486, -0.74496906639882188, -0.36984530523464876]
    q41: [0.18787967101336286, 0.044226720141677389, 4.9318548225320004e-17, 4.8121858018620125e-20, 2.1487098869742188e-16, 0.04704532559612138]
    q42: [0.04704532559612138, 0.22354343279322952, 1.5670166462804698, 1.8, 1.2041040404862522, 0.18787967101336286]
properties:
  dtheta_plus: 1.1737126144008574
  step_length: 0.55000000000000004
  step_height: -0.050000000000000003
  step_duration: 0.7845193262033946
  speed: 0.70106622186310164
  max_abs_torque: 17.843935446891631
  min_normal_force_mg: 0.60104054980311483
  max_friction_ratio: 0.50001186578177725
  swing_clearance_mid: 0.20341072291370707
  cost_of_transport: 0.13096686530486748
  torque_cost: 105.85632177333389
  zero_dynamics_eigenvalue: 0.49814212778733502
  impact_friction_ratio: 0.41169015877037524
  liftoff_velocity: 0.60911913223939229
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 105.856
  max_constraint_violation: 7.11503e-06
  feasible: true
  evaluations: 614
  seconds: 0.0993474
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.05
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
  constraint.periodicity: 7.3888e-07
  constraint.eigenvalue: -0.401858
  constraint.phase_velocity: -8.79122
  constraint.torque_q31: -0.994138
  constraint.torque_q32: -0.996285
  constraint.torque_q41: -0.999089
  constraint.torque_q42: -0.985849
  constraint.normal_force: -0.401041
  constraint.friction+: 7.11503e-06
  constraint.friction-: -0.283998
  constraint.torso: -0.918611
  constraint.reach: -0.4
  constraint.clearance: 1.14981e-06
  constraint.corner_previous_front: -0.745663
  constraint.corner_current_front: -2.8728
  constraint.clearance_mid: -3.06821
  constraint.swing_descent: -2.38873
  constraint.impact_friction+: -0.843042
  constraint.impact_friction-: -0.0816603
  constraint.liftoff: -0.317197
  constraint.speed_min: -1.33688
