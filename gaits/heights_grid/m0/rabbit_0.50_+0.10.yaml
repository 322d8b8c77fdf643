format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37830734961601981
  theta_minus: 0.30603784100904191
bezier:
  degree: 5
  coefficients:
    q31: [-1.1330117996790745, -1.8478771644879748, -0.90417457545075708, 1.1225118244650223, 0.36411598631899733, -0.088642547907558294]
    q32: [-0.088642547907558294, -0.8766912281847814, -0.036059710103430613, -1.5, -1.5, -1.1330117996790745]
    q41: [0.97651054659661141, 1.2190510887979016, 1.6940658945086007e-21, 0.094664885901327725, 0, 0.25646242430370247]
    q42: [0.25646242430370247, 0.63352578949053662, 1.8, 1.7982505852949682, 1.8, 0.97651054659661141]
properties:
  dtheta_plus: 0.57475588193858973
  step_length: 0.50000000000000011
  step_height: 0.10000000000000001
  step_duration: 1.3703512618570453
  speed: 0.36486995262982436
  max_abs_torque: 72.592503615127498
  min_normal_force_mg: 0.60778880418067738
  max_friction_ratio: 0.35211364427507996
  swing_clearance_mid: 0.22128147683106514
  cost_of_transport: 0.54371592859891082
  torque_cost: 3645.748241583844
  zero_dynamics_eigenvalue: 0.4192957724744904
  impact_friction_ratio: 0.16110493842674722
  liftoff_velocity: 0.18107108279944881
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3645.69
  max_constraint_violation: 3.92399e-06
  feasible: true
  evaluations: 8086
  seconds: 1.97703
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.1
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
  constraint.periodicity: -3.92399e-06
  constraint.eigenvalue: -0.480704
  constraint.phase_velocity: -2.7427
  constraint.torque_q31: -0.883579
  constraint.torque_q32: -0.926305
  constraint.torque_q41: -0.765791
  constraint.torque_q42: -0.988359
  constraint.normal_force: -0.407788
  constraint.friction+: -0.171232
  constraint.friction-: -0.185967
  constraint.torso: 4.10896e-07
  constraint.clearance: -1.73129e-07
  constraint.corner_current_back: -3.8305
  constraint.corner_target_near: -4.88825
  constraint.clearance_mid: -3.42563
  constraint.swing_descent: -20.739
  constraint.impact_friction+: -0.334581
  constraint.impact_friction-: -0.652689
  constraint.liftoff: -0.220377
  constraint.speed_min: -0.216404
