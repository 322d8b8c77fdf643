format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.53007254465184828
  theta_minus: 0.20336684462200127
bezier:
  degree: 5
  coefficients:
    q31: [-1.6724867511102777, -3.2374333508587769, -0.95651032139992243, -0.39855181027819858, 0.68582938905950708, -0.47020683335007218]
    q32: [-0.47020683335007218, -1.9181395482941486, 1.4999995909360406, -0.45706259828690915, -1.4999984217388067, -1.6724867511102777]
    q41: [1.1508306530232371, 1.3355751719295674, 5.3433599350853002e-07, 3.170974760256084e-07, 0.3005036253380633, 0.21314959605052514]
    q42: [0.21314959605052514, 0.12267484335941811, 1.7999998825097787, 1.7807216614586125, 1.8, 1.1508306530232371]
properties:
  dtheta_plus: 0.17301799131816931
  step_length: 0.5
  step_height: 0.20000000000000001
  step_duration: 702879.76110887947
  speed: 7.1135922196875949e-07
  max_abs_torque: 300.82384212376627
  min_normal_force_mg: 0.35962469750089798
  max_friction_ratio: 3.1785899204819823
  swing_clearance_mid: 0.47524156342994056
  cost_of_transport: 2.1377240951539727
  torque_cost: 21033052473.864456
  zero_dynamics_eigenvalue: 0.38729532888749707
  impact_friction_ratio: 0.23615522778503029
  liftoff_velocity: 0.037235990004264086
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.94826e+10
  max_constraint_violation: 2980.28
  feasible: false
  evaluations: 2603
  seconds: 0.875174
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.2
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
  constraint.periodicity: -0.498831
  constraint.eigenvalue: -0.512705
  constraint.phase_velocity: 2980.28
  constraint.torque_q31: 2.26498
  constraint.torque_q32: 0.255059
  constraint.torque_q41: -0.102345
  constraint.torque_q42: -0.957677
  constraint.normal_force: -0.159625
  constraint.friction+: -0.405108
  constraint.friction-: 0.93344
  constraint.clearance: 0.125593
  constraint.corner_current_back: -4.61971
  constraint.corner_target_near: -1.91331
  constraint.clearance_mid: -8.50483
  constraint.swing_descent: -28.3177
  constraint.impact_friction+: -0.256782
  constraint.impact_friction-: -0.716448
  constraint.liftoff: -0.188917
