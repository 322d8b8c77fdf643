format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38210603857697534
  theta_minus: 0.26112711326865506
bezier:
  degree: 5
  coefficients:
    q31: [-1.2470990672574782, -1.9933267597361695, -0.96605325349539162, 0.70360509856298936, 0.3880732119647029, -0.16674147143555118]
    q32: [-0.16674147143555118, -0.94752986771094272, 1.5, -0.80272460257149691, -1.5, -1.2470990672574782]
    q41: [1.2000012, 1.5215203757922553, 0, 0, 0, 0.3257523120474064]
    q42: [0.3257523120474064, 0.74050138955624578, 1.8, 1.8, 1.7999999890910676, 1.2000012]
properties:
  dtheta_plus: 0.40907615823550958
  step_length: 0.44999999999999984
  step_height: 0.14999999999999999
  step_duration: 424534.68025739025
  speed: 1.0599840741566044e-06
  max_abs_torque: 128.92297907311377
  min_normal_force_mg: 1.0401779606051056
  max_friction_ratio: 0.35167955671086398
  swing_clearance_mid: 0.37624444611382796
  cost_of_transport: 1.1230677939072069
  torque_cost: 2588883387.4317722
  zero_dynamics_eigenvalue: 0.4476334302478186
  impact_friction_ratio: 0.28991685547052154
  liftoff_velocity: 0.060280658188965178
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 19539.5
  max_constraint_violation: 0.172475
  feasible: false
  evaluations: 1525
  seconds: 0.263625
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.15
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
  constraint.periodicity: -0.172475
  constraint.eigenvalue: -0.452367
  constraint.phase_velocity: -0.0339009
  constraint.torque_q31: 0.0239201
  constraint.torque_q32: -0.646594
  constraint.torque_q41: 2.85966e-06
  constraint.torque_q42: -0.966306
  constraint.normal_force: -0.429006
  constraint.friction+: -0.0578642
  constraint.friction-: 0.00405558
  constraint.torso: 0.0379696
  constraint.reach: -3.69274e-07
  constraint.clearance: 0.0310731
  constraint.corner_current_back: -4.90151
  constraint.corner_target_near: -2.1491
  constraint.clearance_mid: -6.52489
  constraint.swing_descent: -21.4603
  constraint.impact_friction+: -0.201774
  constraint.impact_friction-: -0.758676
  constraint.liftoff: -0.114394
  constraint.speed_min: 0.011927
