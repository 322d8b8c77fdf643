format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.31001515613048003
  theta_minus: 0.20949105227629725
bezier:
  degree: 5
  coefficients:
    q31: [-0.90150164383865772, -0.96182274789957944, -0.35314548608970203, 0.2691658950234454, -0.19013062128559352, -0.16458612730061689]
    q32: [-0.16458612730061689, -0.3844055398916264, -0.037264525997994499, -1.027318690499442, -1.5, -0.90150164383865772]
    q41: [0.57506064978378379, 0.55226592081144565, 5.7177106219829426e-17, 1.4134469257548831e-14, 8.4140949551747904e-16, 0.14024203352125669]
    q42: [0.14024203352125669, 0.40404931294605984, 1.8, 1.7999999999999738, 1.7999999999999938, 0.57506064978378379]
properties:
  dtheta_plus: 0.62756831112109646
  step_length: 0.40000000000000002
  step_height: 0.050000000000000003
  step_duration: 1.268915165879863
  speed: 0.31522989933108797
  max_abs_torque: 62.545306345649237
  min_normal_force_mg: 1.0677471835151211
  max_friction_ratio: 0.3185055305488238
  swing_clearance_mid: 0.22442565904854961
  cost_of_transport: 0.42036312938089748
  torque_cost: 2837.673059729053
  zero_dynamics_eigenvalue: 0.5971767376554743
  impact_friction_ratio: 0.18128607467764626
  liftoff_velocity: 0.29334380001271343
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2837.67
  max_constraint_violation: 2.58037e-06
  feasible: true
  evaluations: 2331
  seconds: 0.404703
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.05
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
  constraint.periodicity: -2.58037e-06
  constraint.eigenvalue: -0.302823
  constraint.phase_velocity: -0.246648
  constraint.torque_q31: -0.826465
  constraint.torque_q32: -0.931495
  constraint.torque_q41: -0.865407
  constraint.torque_q42: -0.974788
  constraint.normal_force: -0.867746
  constraint.friction+: -0.193789
  constraint.friction-: -0.488378
  constraint.torso: -0.409517
  constraint.reach: -0.4
  constraint.clearance: -1.55711e-09
  constraint.corner_current_back: -4.34156
  constraint.corner_target_near: -0.234477
  constraint.clearance_mid: -3.48851
  constraint.swing_descent: -13.6361
  constraint.impact_friction+: -0.67036
  constraint.impact_friction-: -0.313602
  constraint.liftoff: -0.296195
  constraint.speed_min: -0.0507919
