format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33727221507487487
  theta_minus: 0.50486403375712152
bezier:
  degree: 5
  coefficients:
    q31: [-0.80640838851713292, -0.93063260785500423, -0.28354504505017264, 0.034334573756895734, -0.019962503636798495, 0.13989686152752323]
    q32: [0.13989686152752323, -0.057431652349534706, 0.3715705933983387, -0.77438747516177775, -1.0860547350494034, -0.80640838851713292]
    q41: [0.22470915185582957, 0.36957333925017011, 0, 0, 2.0616189013106592e-16, 0.016371149430509942]
    q42: [0.016371149430509942, 0.23090445110416072, 0.24398860268523204, 1.8, 1.1854078310000673, 0.22470915185582957]
properties:
  dtheta_plus: 1.0227555057616711
  step_length: 0.64999999999999991
  step_height: -0.050000000000000003
  step_duration: 0.96378223396366169
  speed: 0.67442621070820385
  max_abs_torque: 28.184591737201607
  min_normal_force_mg: 0.4050868764494826
  max_friction_ratio: 0.50001573220732431
  swing_clearance_mid: 0.13010575866499674
  cost_of_transport: 0.12623810087997564
  torque_cost: 336.37915518660304
  zero_dynamics_eigenvalue: 0.41332265075693986
  impact_friction_ratio: 0.50000214300542223
  liftoff_velocity: 0.54137606951906414
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 336.38
  max_constraint_violation: 6.42584e-06
  feasible: true
  evaluations: 648
  seconds: 0.105567
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: 1.15256e-06
  constraint.eigenvalue: -0.486677
  constraint.phase_velocity: -7.29882
  constraint.torque_q31: -0.964695
  constraint.torque_q32: -0.970579
  constraint.torque_q41: -0.997906
  constraint.torque_q42: -0.99755
  constraint.normal_force: -0.205087
  constraint.friction+: 6.42584e-06
  constraint.friction-: -0.282705
  constraint.torso: -0.288551
  constraint.reach: -0.4
  constraint.clearance: 1.67554e-06
  constraint.corner_previous_front: -0.493676
  constraint.corner_current_front: -1.70694
  constraint.clearance_mid: -1.60212
  constraint.swing_descent: -2.15735
  constraint.impact_friction+: -0.894428
  constraint.impact_friction-: 1.91676e-06
  constraint.liftoff: -0.27015
  constraint.speed_min: -1.24808
