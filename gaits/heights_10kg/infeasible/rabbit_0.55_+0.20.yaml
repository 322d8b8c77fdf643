format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.53561221675983073
  theta_minus: 0.27063485915498764
bezier:
  degree: 5
  coefficients:
    q31: [-1.7356122163725605, -3.7006961173256991, -0.707774019263674, -0.41065388166816824, 0.97824914584386957, -0.4187722812472493]
    q32: [-0.4187722812472493, -2.3486780880813036, 1.4999999999507769, -1.5, -1.5, -1.7356122163725605]
    q41: [1.2, 1.519750937241612, 0, 0, 0, 0.17881428157901388]
    q42: [0.17881428157901388, 0.42320076138847273, 1.8, 1.8, 1.8, 1.2]
properties:
  dtheta_plus: 0.30962431191584894
  step_length: 0.55000000000000016
  step_height: 0.20000000000000001
  step_duration: 659779.47003653168
  speed: 8.3361187332722993e-07
  max_abs_torque: 110.80711297701599
  min_normal_force_mg: 0.65482367659144458
  max_friction_ratio: 0.75716534377006639
  swing_clearance_mid: 0.32558890186819667
  cost_of_transport: 1.4771172012150258
  torque_cost: 5646067093.470376
  zero_dynamics_eigenvalue: 0.33070038716772443
  impact_friction_ratio: 0.25769152635456638
  liftoff_velocity: 0.066168739607766813
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.35805e+09
  max_constraint_violation: 279.671
  feasible: false
  evaluations: 750
  seconds: 0.192939
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -0.317149
  constraint.eigenvalue: -0.5693
  constraint.phase_velocity: 279.671
  constraint.torque_q31: -0.295345
  constraint.torque_q32: -0.781059
  constraint.torque_q41: -0.569078
  constraint.torque_q42: -0.987211
  constraint.normal_force: -0.460325
  constraint.friction+: -0.366552
  constraint.friction-: 0.175059
  constraint.clearance: 0.0846762
  constraint.corner_current_back: -4.73206
  constraint.corner_target_near: -3.11247
  constraint.clearance_mid: -5.51178
  constraint.swing_descent: -28.2421
  constraint.impact_friction+: -0.234643
  constraint.impact_friction-: -0.733722
  constraint.liftoff: -0.1678
