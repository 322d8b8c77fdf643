format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29795195725635198
  theta_minus: 0.47556130182103357
bezier:
  degree: 5
  coefficients:
    q31: [-0.52631511962306154, -0.44596613348476144, -0.082150391501363815, 0.08330468435836208, 0.14372647857674606, 0.33237959656129568]
    q32: [0.33237959656129568, 0.25924444481430992, 0.27484655365172239, -0.79861968355981094, -0.88808930928433849, -0.52631511962306154]
    q41: [0.19332349363328138, 0.14749801788378372, 3.9321810510386385e-17, 8.3373664756477596e-17, 0, 0.022960579419338024]
    q42: [0.022960579419338024, 0.21228363707578507, 0.88121859345495179, 1.8, 1.2141325907381189, 0.19332349363328138]
properties:
  dtheta_plus: 1.0671422472798853
  step_length: 0.60000000000000009
  step_height: -0.050000000000000003
  step_duration: 0.91256108719566587
  speed: 0.65749023097601322
  max_abs_torque: 20.159011444869886
  min_normal_force_mg: 0.53683906417372074
  max_friction_ratio: 0.50001191634753062
  swing_clearance_mid: 0.16043502602612383
  cost_of_transport: 0.132753597104109
  torque_cost: 202.44351746664623
  zero_dynamics_eigenvalue: 0.46078586377215314
  impact_friction_ratio: 0.44256934997344943
  liftoff_velocity: 0.56656058058651848
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 202.444
  max_constraint_violation: 6.40692e-06
  feasible: true
  evaluations: 646
  seconds: 0.105033
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: 8.74191e-07
  constraint.eigenvalue: -0.439214
  constraint.phase_velocity: -6.75516
  constraint.torque_q31: -0.982081
  constraint.torque_q32: -0.992678
  constraint.torque_q41: -0.999107
  constraint.torque_q42: -0.991151
  constraint.normal_force: -0.336839
  constraint.friction+: 6.40692e-06
  constraint.friction-: -0.310096
  constraint.torso: -0.727708
  constraint.reach: -0.4
  constraint.clearance: 1.35805e-06
  constraint.corner_previous_front: -0.642056
  constraint.corner_current_front: -2.25124
  constraint.clearance_mid: -2.2087
  constraint.swing_descent: -2.17137
  constraint.impact_friction+: -0.86193
  constraint.impact_friction-: -0.0525173
  constraint.liftoff: -0.289751
  constraint.speed_min: -1.19163
