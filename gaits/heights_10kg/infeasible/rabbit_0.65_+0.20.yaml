format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59657149647716246
  theta_minus: 0.35785760578550213
bezier:
  degree: 5
  coefficients:
    q31: [-1.7965714964771622, -2.5970182685529597, -0.68151176257918933, 0.61516544870465129, -0.47778628432425491, -0.33315700900109513]
    q32: [-0.33315700900109513, -0.26354361021028394, 1.5, -1.5, -1.5, -1.7965714964771622]
    q41: [1.2, 1.4882686820350741, 1.2421149070233894e-11, 0, 1.7999999753203011, 0.18202922957319459]
    q42: [0.18202922957319459, -1.3337734989034449, 1.7999999999938323, 1.7999999999935115, 1.7999999999896608, 1.2]
properties:
  dtheta_plus: 0.81471784419601645
  step_length: 0.65000000000000013
  step_height: 0.20000000000000001
  step_duration: 574248.96579308016
  speed: 1.1319132270483102e-06
  max_abs_torque: 124.43391263172549
  min_normal_force_mg: 0.19230831704321835
  max_friction_ratio: 0.8401883759669031
  swing_clearance_mid: 0.1771546449249492
  cost_of_transport: 1.1420876594080906
  torque_cost: 4799695817.4746084
  zero_dynamics_eigenvalue: 0.43442280341980505
  impact_friction_ratio: 0.17446738095355988
  liftoff_velocity: 0.041292875708883181
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.40987e+09
  max_constraint_violation: 58.9835
  feasible: false
  evaluations: 367
  seconds: 0.104145
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.65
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
  constraint.periodicity: -0.0829454
  constraint.eigenvalue: -0.465577
  constraint.phase_velocity: 58.9835
  constraint.torque_q31: -0.469993
  constraint.torque_q32: -0.745228
  constraint.torque_q41: -0.168948
  constraint.torque_q42: -0.938501
  constraint.normal_force: 0.0808346
  constraint.friction+: -0.261635
  constraint.friction-: 0.142469
  constraint.clearance: 0.0343692
  constraint.corner_current_back: -3.13254
  constraint.corner_target_near: -0.324391
  constraint.clearance_mid: -2.54309
  constraint.swing_descent: -9.80387
  constraint.impact_friction+: -0.664431
  constraint.impact_friction-: -0.320689
  constraint.liftoff: -0.0536679
