format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46087435991818315
  theta_minus: 0.35597272543562203
bezier:
  degree: 5
  coefficients:
    q31: [-1.3178026431770176, -1.6916266910433218, -0.90658303041779154, 0.2491758383870902, -0.52321591095491404, -0.12784274373060101]
    q32: [-0.12784274373060101, 0.22204538549004349, 0.71753169433051711, -1.4999999999999998, -1.5, -1.3178026431770176]
    q41: [0.88088746108053662, 1.24900776507998, 0, 6.6845812612191893e-16, 1.0499601975048205, 0.13466183289531394]
    q42: [0.13466183289531394, -0.95021983706768287, 1.8, 1.8, 1.6786243366437779, 0.88088746108053662]
properties:
  dtheta_plus: 0.93600250663433004
  step_length: 0.59999999999999998
  step_height: 0.10000000000000001
  step_duration: 1.2278922209394683
  speed: 0.48864223566864534
  max_abs_torque: 133.61657622251803
  min_normal_force_mg: 0.51552608922872167
  max_friction_ratio: 0.4310703934623234
  swing_clearance_mid: 0.21694439021519607
  cost_of_transport: 0.65073895554798511
  torque_cost: 8237.0617669678104
  zero_dynamics_eigenvalue: 0.55261516203519179
  impact_friction_ratio: 0.35446987279049058
  liftoff_velocity: 0.078217294015848399
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8237.06
  max_constraint_violation: 1.888e-06
  feasible: true
  evaluations: 1399
  seconds: 0.235977
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.1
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
  constraint.periodicity: -1.888e-06
  constraint.eigenvalue: -0.347385
  constraint.phase_velocity: -3.54204
  constraint.torque_q31: -0.627264
  constraint.torque_q32: -0.727174
  constraint.torque_q41: -0.206512
  constraint.torque_q42: -0.91896
  constraint.normal_force: -0.315524
  constraint.friction+: -0.204246
  constraint.friction-: -0.176054
  constraint.torso: 4.49221e-09
  constraint.reach: -0.4
  constraint.clearance: 2.38515e-10
  constraint.corner_current_back: -3.56456
  constraint.corner_target_near: -9.83645e-10
  constraint.clearance_mid: -3.33889
  constraint.swing_descent: -8.00373
  constraint.impact_friction+: -0.80537
  constraint.impact_friction-: -0.137168
  constraint.liftoff: -0.0687422
  constraint.speed_min: -0.628834
