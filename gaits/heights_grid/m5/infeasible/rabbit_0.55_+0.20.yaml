format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59113615915552919
  theta_minus: 0.19954873256999717
bezier:
  degree: 5
  coefficients:
    q31: [-1.3639460167822244, -2.5176592404302225, -0.086875849648270664, -0.47610790868539871, 0.50686998797371885, -0.11817602945685368]
    q32: [-0.11817602945685368, -1.1936142421820906, 1.1332895066966018, -1.5, -1.499999999999482, -1.3639460167822244]
    q41: [0.99715564456148187, 1.3271583938766667, 4.6139266920650042e-12, 3.8371989520689306e-12, 6.0307865568284996e-12, 0.086985453361793488]
    q42: [0.086985453361793488, 0.25842641430699292, 1.7999999999979894, 1.7999999999998297, 1.8, 0.99715564456148187]
properties:
  dtheta_plus: 0
  step_length: 0.55000000000000016
  step_height: 0.20000000000000001
  step_duration: 790684.8917255241
  speed: 6.9559948059678551e-07
  max_abs_torque: 54.562726768332368
  min_normal_force_mg: 0.66007022944196059
  max_friction_ratio: 0.41783437671281154
  swing_clearance_mid: 0.23017636351434792
  cost_of_transport: 0.59820520804281241
  torque_cost: 2142151989.3103671
  zero_dynamics_eigenvalue: 0.41037980689378001
  impact_friction_ratio: 0.033488253586743198
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.12311e+08
  max_constraint_violation: 9.81293
  feasible: false
  evaluations: 779
  seconds: 0.204053
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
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
  constraint.periodicity: -0.794494
  constraint.eigenvalue: -0.48962
  constraint.phase_velocity: 9.81293
  constraint.torque_q31: 0.00014359
  constraint.torque_q32: -0.800107
  constraint.torque_q41: -0.670321
  constraint.torque_q42: -0.97674
  constraint.normal_force: -0.238608
  constraint.friction+: -0.0627492
  constraint.friction-: 0.0164925
  constraint.torso: 0.102184
  constraint.clearance: 0.198196
  constraint.corner_current_back: -4.52956
  constraint.corner_target_near: -1.52067
  constraint.clearance_mid: -3.60353
  constraint.swing_descent: -20.4857
  constraint.impact_friction+: -0.533189
  constraint.impact_friction-: -0.46625
  constraint.liftoff: -0.167195
  constraint.speed_min: 0.999993
