format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.32320196040902349
  theta_minus: 0.26389266372382547
bezier:
  degree: 5
  coefficients:
    q31: [-1.0269769785999325, -1.0949427175640054, -0.65666282287946132, 0.45835720361065757, -0.17521519529671528, -0.17603578828374633]
    q32: [-0.17603578828374633, -0.37096607345291199, -0.72807155346667563, -0.68768642748261388, -1.4999999999999998, -1.0269769785999325]
    q41: [0.62957566287303068, 0.61379058998422109, 0, 5.8783027748264376e-18, 7.9305153752578378e-17, 0.10188253050635623]
    q42: [0.10188253050635623, 0.29444055566474342, 1.7999999999999974, 1.7999999999999998, 1.8, 0.62957566287303068]
properties:
  dtheta_plus: 0.7836489553557916
  step_length: 0.45000000000000018
  step_height: 0.050000000000000003
  step_duration: 1.1373653164066979
  speed: 0.39565124196128526
  max_abs_torque: 38.175851341313859
  min_normal_force_mg: 0.51806826025708363
  max_friction_ratio: 0.49999992509271785
  swing_clearance_mid: 0.21510810524981946
  cost_of_transport: 0.25702231720868529
  torque_cost: 988.78743916285316
  zero_dynamics_eigenvalue: 0.4892913791619547
  impact_friction_ratio: 0.2425823636017484
  liftoff_velocity: 0.35858046078089933
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 988.785
  max_constraint_violation: 2.7059e-06
  feasible: true
  evaluations: 715
  seconds: 0.113266
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.05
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
  constraint.periodicity: -2.7059e-06
  constraint.eigenvalue: -0.410709
  constraint.phase_velocity: -2.01142
  constraint.torque_q31: -0.935398
  constraint.torque_q32: -0.942171
  constraint.torque_q41: -0.947951
  constraint.torque_q42: -0.979066
  constraint.normal_force: -0.318067
  constraint.friction+: 4.54284e-07
  constraint.friction-: -0.311144
  constraint.torso: -0.217764
  constraint.reach: -0.4
  constraint.clearance: -2.5757e-10
  constraint.corner_current_back: -4.24011
  constraint.corner_target_near: -0.0651184
  constraint.clearance_mid: -3.30216
  constraint.swing_descent: -12.0367
  constraint.impact_friction+: -0.721653
  constraint.impact_friction-: -0.250162
  constraint.liftoff: -0.318464
  constraint.speed_min: -0.318861
