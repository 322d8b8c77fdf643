format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1704739112834068
  theta_minus: 0.20944224788170718
bezier:
  degree: 5
  coefficients:
    q31: [-0.31758726496249556, -0.10158919930979993, -0.01854439099210459, 0.085474723623434917, 0.10396766654518219, 0.12696688785716329]
    q32: [0.12696688785716329, 0.096328662407655613, -0.36038086637175137, -0.75213034198019102, -0.64038219863740775, -0.31758726496249556]
    q41: [0.29539267061507696, 0.042365865543388004, 6.2631960450129906e-18, 1.8958820882439473e-19, 2.9453177230923567e-17, 0.16611668330598725]
    q42: [0.16611668330598725, 0.38004084678468619, 1.6915276823559946, 1.8, 1.1179205242212815, 0.29539267061507696]
properties:
  dtheta_plus: 0.81524405333283478
  step_length: 0.29999999999999999
  step_duration: 0.71458223122199138
  speed: 0.41982572038906785
  max_abs_torque: 13.653929928801512
  min_normal_force_mg: 0.63594243181788801
  max_friction_ratio: 0.34342077942807225
  swing_clearance_mid: 0.18842244702277172
  cost_of_transport: 0.13837569489728435
  torque_cost: 89.233272717742892
  zero_dynamics_eigenvalue: 0.6802511800875225
  impact_friction_ratio: 0.33740891806768875
  liftoff_velocity: 0.45315785025805466
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 89.2327
  max_constraint_violation: 4.22563e-06
  feasible: true
  evaluations: 615
  seconds: 0.0968054
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -4.22563e-06
  constraint.eigenvalue: -0.219749
  constraint.phase_velocity: -2.72862
  constraint.torque_q31: -0.994418
  constraint.torque_q32: -0.998312
  constraint.torque_q41: -0.997204
  constraint.torque_q42: -0.991714
  constraint.normal_force: -0.435939
  constraint.friction+: -0.107084
  constraint.friction-: -0.279037
  constraint.torso: -0.986527
  constraint.reach: -0.4
  constraint.clearance: -7.25537e-07
  constraint.clearance_mid: -2.76845
  constraint.swing_descent: -5.55262
  constraint.impact_friction+: -0.79346
  constraint.impact_friction-: -0.154058
  constraint.liftoff: -0.435015
  constraint.speed_min: -0.399439
