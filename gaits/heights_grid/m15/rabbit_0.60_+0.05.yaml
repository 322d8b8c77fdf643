format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43868577052739233
  theta_minus: 0.34458384654701452
bezier:
  degree: 5
  coefficients:
    q31: [-1.1969887050857579, -1.6117180179842949, -0.60402294496231801, 0.44907670723275439, -0.28532700720557103, -0.18440911719659819]
    q32: [-0.18440911719659819, -0.37191548515098882, -0.11116086951235565, -0.59144951027452131, -1.4999999999999967, -1.1969887050857579]
    q41: [0.48683121660870526, 1.0671560530905186, 2.7166184679940954e-15, 9.1077171066706545e-15, 3.2495436463192418e-15, 0.02821127497919939]
    q42: [0.02821127497919939, 0.16759618363535642, 1.7999999999999923, 1.8, 1.0589524718637575, 0.48683121660870526]
properties:
  dtheta_plus: 0.86633243509001701
  step_length: 0.59999999999999987
  step_height: 0.050000000000000003
  step_duration: 1.3409345826062939
  speed: 0.44744912077203342
  max_abs_torque: 80.490152571705522
  min_normal_force_mg: 0.89194681992215186
  max_friction_ratio: 0.49999996729881901
  swing_clearance_mid: 0.20738506448226812
  cost_of_transport: 0.36693414592789014
  torque_cost: 3101.5820663328268
  zero_dynamics_eigenvalue: 0.4724322719337708
  impact_friction_ratio: 0.31907328093108311
  liftoff_velocity: 0.2538777432531254
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3101.57
  max_constraint_violation: 2.6842e-06
  feasible: true
  evaluations: 750
  seconds: 0.122963
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.05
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
  constraint.periodicity: -2.6842e-06
  constraint.eigenvalue: -0.427568
  constraint.phase_velocity: -1.42349
  constraint.torque_q31: -0.712056
  constraint.torque_q32: -0.836285
  constraint.torque_q41: -0.943614
  constraint.torque_q42: -0.989808
  constraint.normal_force: -0.691946
  constraint.friction+: 3.20807e-07
  constraint.friction-: -0.289032
  constraint.torso: 3.07247e-08
  constraint.clearance: -1.70506e-08
  constraint.corner_current_back: -3.16218
  constraint.corner_target_near: -3.73467e-08
  constraint.clearance_mid: -3.1477
  constraint.swing_descent: -6.1325
  constraint.impact_friction+: -0.780315
  constraint.impact_friction-: -0.172365
  constraint.liftoff: -0.172575
  constraint.speed_min: -0.491531
