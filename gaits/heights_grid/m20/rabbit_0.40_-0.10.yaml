format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12803471236884997
  theta_minus: 0.40648391830807412
bezier:
  degree: 5
  coefficients:
    q31: [-0.1040521739696162, 0.08865729974166052, -0.019891932741908896, 0.18701206898871167, 0.16245998419824118, 0.14271632147531998]
    q32: [0.14271632147531998, -0.010218532645729472, -0.6557181249386087, -0.70065373471588466, -0.39116377615908215, -0.1040521739696162]
    q41: [0.10823162639627056, -0.076936829450352226, 5.2454897538886701e-18, 0, 0.37362359396677008, 0.68373189686024649]
    q42: [0.68373189686024649, 1.1384724214285518, 1.8, 1.8, 0.96107174130265138, 0.10823162639627056]
properties:
  dtheta_plus: 0.84169698708563345
  step_length: 0.39999999999999997
  step_height: -0.10000000000000001
  step_duration: 0.61134506406236289
  speed: 0.65429496942694909
  max_abs_torque: 14.433182776683516
  min_normal_force_mg: 0.19020422882472929
  max_friction_ratio: 0.28807588565940423
  swing_clearance_mid: 0.220961491353179
  cost_of_transport: 0.20338175376352388
  torque_cost: 121.39494397327068
  zero_dynamics_eigenvalue: 0.3633230162381258
  impact_friction_ratio: 0.19377823149837337
  liftoff_velocity: 0.74868595886813427
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 121.394
  max_constraint_violation: 7.56514e-06
  feasible: true
  evaluations: 833
  seconds: 0.134049
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.1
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
  constraint.periodicity: -7.56514e-06
  constraint.eigenvalue: -0.536677
  constraint.phase_velocity: -7.90663
  constraint.torque_q31: -0.998414
  constraint.torque_q32: -0.993185
  constraint.torque_q41: -0.990742
  constraint.torque_q42: -0.992349
  constraint.normal_force: 4.49905e-06
  constraint.friction+: -0.0589997
  constraint.friction-: -0.133682
  constraint.torso: -0.869836
  constraint.reach: -0.4
  constraint.clearance: -1.12355e-07
  constraint.corner_previous_front: -0.195786
  constraint.corner_current_front: -3.31897
  constraint.clearance_mid: -3.41923
  constraint.swing_descent: -5.66469
  constraint.impact_friction+: -0.681108
  constraint.impact_friction-: -0.300629
  constraint.liftoff: -0.40672
  constraint.speed_min: -1.181
