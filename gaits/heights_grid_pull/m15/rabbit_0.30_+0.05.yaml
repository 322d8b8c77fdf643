format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24695867211012051
  theta_minus: 0.14397852758711646
bezier:
  degree: 5
  coefficients:
    q31: [-0.79966061527855947, -0.78550361059084461, -0.34787043482001961, 0.13621756838687327, -0.15735715446808415, -0.1988011610708228]
    q32: [-0.1988011610708228, -0.45832012059327421, -0.54911787112284283, -1.5, -1.5, -0.79966061527855947]
    q41: [0.63259550459343639, 0.46753799111582978, 0, 0, 8.2704907015611643e-17, 0.21275099557243687]
    q42: [0.21275099557243687, 0.5572316232616219, 1.8, 1.3641193704759309, 1.7999999999999998, 0.63259550459343639]
properties:
  dtheta_plus: 0.48936432815994363
  step_length: 0.29999999999999993
  step_height: 0.050000000000000003
  step_duration: 0.99997059020870582
  speed: 0.30000882319687655
  max_abs_torque: 51.386346716580078
  min_normal_force_mg: 0.83994220045901791
  max_friction_ratio: 0.19404591749176212
  swing_clearance_mid: 0.18808322333863003
  cost_of_transport: 0.56859797599688733
  torque_cost: 2863.1610846272465
  zero_dynamics_eigenvalue: 0.60155830539666655
  impact_friction_ratio: 0.023368264033154722
  liftoff_velocity: 0.34855831635071338
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, height 0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2863.14
  max_constraint_violation: 7.33051e-06
  feasible: true
  evaluations: 1649
  seconds: 0.406443
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: 6.34437e-06
  constraint.eigenvalue: -0.298442
  constraint.phase_velocity: -1.18741
  constraint.torque_q31: -0.884379
  constraint.torque_q32: -0.929492
  constraint.torque_q41: -0.904021
  constraint.torque_q42: -0.966697
  constraint.normal_force: -0.639947
  constraint.friction+: -0.256986
  constraint.friction-: -0.548161
  constraint.torso: -0.522029
  constraint.contact_pull: 7.33051e-06
  constraint.reach: 7.81935e-07
  constraint.clearance: 5.1507e-07
  constraint.corner_current_back: -2.87961
  constraint.corner_target_near: -3.29586
  constraint.clearance_mid: -2.76166
  constraint.swing_descent: -22.3861
  constraint.touchdown_forward: -2.98168e-06
  constraint.impact_friction+: -0.476502
  constraint.impact_friction-: -0.523225
  constraint.liftoff: -0.451413
  constraint.speed_min: 2.60952e-06
