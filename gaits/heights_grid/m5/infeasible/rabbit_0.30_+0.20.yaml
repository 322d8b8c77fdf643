format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.52995650861178645
  theta_minus: -0.043836890278891094
bezier:
  degree: 5
  coefficients:
    q31: [-1.0329259377934144, -1.8447312986233559, 0.043587191373486711, -0.12643411770012497, 0.38201404541517192, -0.21950114628048839]
    q32: [-0.21950114628048839, -1.2011816612053317, 0.41847228005396631, -0.47916459783612009, -1.5, -1.0329259377934144]
    q41: [1.2000012, 1.6082847621342342, 0, 0.82819826919770123, 0, 0.54539085363993844]
    q42: [0.54539085363993844, 1.3488963083156627, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999977
  step_height: 0.20000000000000001
  step_duration: 486119.61833289743
  speed: 6.1713205697976599e-07
  max_abs_torque: 168.5470353577133
  min_normal_force_mg: -0.78773643295060192
  max_friction_ratio: 140.08614411169199
  swing_clearance_mid: 0.20215883762054301
  cost_of_transport: 1.9551510853818099
  torque_cost: 12569645301.181534
  zero_dynamics_eigenvalue: 0.42506378909776549
  impact_friction_ratio: 0.19524746646089333
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.3 m, height 0.2 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.20999e+10
  max_constraint_violation: 437.1
  feasible: false
  evaluations: 264
  seconds: 0.0940647
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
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
  constraint.periodicity: -2.24561
  constraint.eigenvalue: -0.474936
  constraint.phase_velocity: 437.1
  constraint.torque_q31: 0.261558
  constraint.torque_q32: -0.715717
  constraint.torque_q41: -0.718472
  constraint.torque_q42: -0.985881
  constraint.normal_force: 0.985771
  constraint.friction+: 0.276708
  constraint.friction-: 0.693799
  constraint.torso: -0.334438
  constraint.clearance: 0.22037
  constraint.corner_current_back: -4.71989
  constraint.corner_target_near: -2.11957
  constraint.clearance_mid: -3.04318
  constraint.swing_descent: -37.0876
  constraint.impact_friction+: -0.299105
  constraint.impact_friction-: -0.682363
  constraint.liftoff: -0.228019
  constraint.speed_min: 0.999998
