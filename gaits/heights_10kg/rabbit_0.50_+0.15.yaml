format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42056390817521916
  theta_minus: 0.28804837091849722
bezier:
  degree: 5
  coefficients:
    q31: [-1.5629735113317513, -2.9899482571249827, -0.95651032139992243, -0.39855181027819858, 0.68582938905950708, -0.38552530705357624]
    q32: [-0.38552530705357624, -1.7078917337321731, 1.4999995909360406, -0.45706259828690915, -1.4999984217388067, -1.5629735113317513]
    q41: [1.1508214464194426, 1.3135077248883043, 5.3433599350853002e-07, 3.170974760256084e-07, 0.3005036253380633, 0.21314959605052514]
    q42: [0.21314959605052514, 0.12318028679078802, 1.7999998825097787, 1.7807216614586125, 1.8, 1.1508214464194426]
properties:
  dtheta_plus: 0.40133341420358304
  step_length: 0.5
  step_height: 0.14999999999999999
  step_duration: 1.5795611342199734
  speed: 0.31654362035624056
  max_abs_torque: 93.693886279457004
  min_normal_force_mg: 0.79280617529530761
  max_friction_ratio: 0.33661817933518878
  swing_clearance_mid: 0.53308020518366672
  cost_of_transport: 1.0327773628519961
  torque_cost: 11023.425318157284
  zero_dynamics_eigenvalue: 0.42532215238530141
  impact_friction_ratio: 0.36491271116515089
  liftoff_velocity: 0.084831310093752638
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 11023.4
  max_constraint_violation: 6.80715e-06
  feasible: true
  evaluations: 1991
  seconds: 0.509202
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -6.80715e-06
  constraint.eigenvalue: -0.474678
  constraint.phase_velocity: -2.50245
  constraint.torque_q31: -0.656828
  constraint.torque_q32: -0.909573
  constraint.torque_q41: -0.616769
  constraint.torque_q42: -0.985533
  constraint.normal_force: -0.592805
  constraint.friction+: -0.425175
  constraint.friction-: -0.226635
  constraint.clearance: 3.51615e-07
  constraint.corner_current_back: -4.71774
  constraint.corner_target_near: -2.04425
  constraint.clearance_mid: -9.6616
  constraint.swing_descent: -26.9162
  constraint.impact_friction+: -0.126902
  constraint.impact_friction-: -0.812506
  constraint.liftoff: -0.188505
