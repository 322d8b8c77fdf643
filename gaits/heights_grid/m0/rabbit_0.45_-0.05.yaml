format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18591331814842854
  theta_minus: 0.39163506590303798
bezier:
  degree: 5
  coefficients:
    q31: [-0.18644652344860019, 0.034481494162368426, 0.1380846986134083, 0.18021198713649947, 0.33038512628520478, 0.34944122953591134]
    q32: [0.34944122953591134, 0.25728905682425396, -0.17371807679000897, -0.7210956475458028, -0.47754738526725143, -0.18644652344860019]
    q41: [0.17978261456774849, -0.017162663187860111, 0, 0, 0.014358450229326728, 0.26310387670165852]
    q42: [0.26310387670165852, 0.64359022534270705, 1.8, 1.8, 1.0450839958677307, 0.17978261456774849]
properties:
  dtheta_plus: 1.1083387805842491
  step_length: 0.45000000000000001
  step_height: -0.050000000000000003
  step_duration: 0.62220578970132956
  speed: 0.72323338588027031
  max_abs_torque: 10.517423986524621
  min_normal_force_mg: 0.32062135601092934
  max_friction_ratio: 0.50002393568685277
  swing_clearance_mid: 0.21695838244352397
  cost_of_transport: 0.11027669526577061
  torque_cost: 57.519706871791911
  zero_dynamics_eigenvalue: 0.49834809096616484
  impact_friction_ratio: 0.36302990487266296
  liftoff_velocity: 0.67172227438732646
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 57.5197
  max_constraint_violation: 7.63405e-06
  feasible: true
  evaluations: 674
  seconds: 0.108259
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.05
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
  constraint.periodicity: 7.48335e-07
  constraint.eigenvalue: -0.401652
  constraint.phase_velocity: -11.0097
  constraint.torque_q31: -0.99734
  constraint.torque_q32: -0.997957
  constraint.torque_q41: -0.999328
  constraint.torque_q42: -0.995084
  constraint.normal_force: -0.120622
  constraint.friction+: 7.63405e-06
  constraint.friction-: -0.305178
  constraint.torso: -0.847911
  constraint.reach: -0.4
  constraint.clearance: 8.1603e-07
  constraint.corner_previous_front: -0.559759
  constraint.corner_current_front: -3.00801
  constraint.clearance_mid: -3.33917
  constraint.swing_descent: -3.55437
  constraint.impact_friction+: -0.811228
  constraint.impact_friction-: -0.128749
  constraint.liftoff: -0.391479
  constraint.speed_min: -1.41078
