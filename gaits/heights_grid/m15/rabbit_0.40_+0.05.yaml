format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30745757788442168
  theta_minus: 0.21237412033054123
bezier:
  degree: 5
  coefficients:
    q31: [-0.90437315411690555, -0.94496781267544494, -0.39182376474406722, 0.28842525375573302, -0.18398316658834399, -0.16315924899025366]
    q32: [-0.16315924899025366, -0.37254006342416557, -0.20824066717989081, -1.0501760423134656, -1.5, -0.90437315411690555]
    q41: [0.58560008952812537, 0.54360706078793974, 1.0038306155380877e-16, 0, 7.4010577497118106e-20, 0.14283567570474731]
    q42: [0.14283567570474731, 0.40236625598814996, 1.8, 1.8, 1.7999999999999985, 0.58560008952812537]
properties:
  dtheta_plus: 0.65030271013900132
  step_length: 0.40000000000000008
  step_height: 0.050000000000000003
  step_duration: 1.2230310824818271
  speed: 0.32705628313902124
  max_abs_torque: 55.572479532004934
  min_normal_force_mg: 0.91684081334916512
  max_friction_ratio: 0.35384031842606456
  swing_clearance_mid: 0.21859363201455634
  cost_of_transport: 0.38677795863579756
  torque_cost: 2253.7700472165907
  zero_dynamics_eigenvalue: 0.57879792914901851
  impact_friction_ratio: 0.1726008960953952
  liftoff_velocity: 0.31535594050298993
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2253.77
  max_constraint_violation: 2.59665e-06
  feasible: true
  evaluations: 1789
  seconds: 0.430651
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.59665e-06
  constraint.eigenvalue: -0.321202
  constraint.phase_velocity: -0.543267
  constraint.torque_q31: -0.864393
  constraint.torque_q32: -0.938366
  constraint.torque_q41: -0.889065
  constraint.torque_q42: -0.971887
  constraint.normal_force: -0.716839
  constraint.friction+: -0.134004
  constraint.friction-: -0.446349
  constraint.torso: -0.408923
  constraint.clearance: -2.36727e-11
  constraint.corner_current_back: -4.28195
  constraint.corner_target_near: -0.277589
  constraint.clearance_mid: -3.37187
  constraint.swing_descent: -13.9221
  constraint.impact_friction+: -0.662801
  constraint.impact_friction-: -0.322629
  constraint.liftoff: -0.314218
  constraint.speed_min: -0.090211
