format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46282131239639146
  theta_minus: 0.069698200782555564
bezier:
  degree: 5
  coefficients:
    q31: [-1.1460112462592373, -1.6451198764431025, -0.091359780400822932, 0.033807127670938276, 0.31375012015344406, -0.14840499206007643]
    q32: [-0.14840499206007643, -0.70730069297664944, 1.5, -1.3711771652231926, -1.4999999999997575, -1.1460112462592373]
    q41: [1.2000012, 1.3849555817395862, 0, 3.4045834727824964e-13, 0, 0.26982771795957211]
    q42: [0.26982771795957211, 0.56683075977486386, 1.8, 1.7999999999919172, 1.799999999999943, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999987
  step_height: 0.20000000000000001
  step_duration: 532519.51317894505
  speed: 6.5725291062223983e-07
  max_abs_torque: 88.414808329433697
  min_normal_force_mg: 0.60600945039773613
  max_friction_ratio: 0.40361913645055808
  swing_clearance_mid: 0.24135713654176136
  cost_of_transport: 1.2154954727078318
  torque_cost: 4311899895.7968836
  zero_dynamics_eigenvalue: 0.52545044505316629
  impact_friction_ratio: 0.23338091900951621
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.25683e+09
  max_constraint_violation: 68.4908
  feasible: false
  evaluations: 315
  seconds: 0.0670802
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
  settings.step_height: 0.2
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
  constraint.periodicity: -1.962
  constraint.eigenvalue: -0.37455
  constraint.phase_velocity: 68.4908
  constraint.torque_q31: -0.865728
  constraint.torque_q32: -0.901936
  constraint.torque_q41: -0.226449
  constraint.torque_q42: -0.988794
  constraint.normal_force: -0.413776
  constraint.friction+: -0.388862
  constraint.friction-: -0.090392
  constraint.torso: -0.596354
  constraint.clearance: 0.278413
  constraint.corner_current_back: -4.76641
  constraint.corner_target_near: -2.08231
  constraint.clearance_mid: -3.82714
  constraint.swing_descent: -25.7971
  constraint.impact_friction+: -0.259642
  constraint.impact_friction-: -0.714189
  constraint.liftoff: -0.131788
  constraint.speed_min: 0.999998
