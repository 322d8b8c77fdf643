format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42036203686864643
  theta_minus: 0.32615114167532511
bezier:
  degree: 5
  coefficients:
    q31: [-1.3696291819941036, -2.1339395197102018, -1.2189731404945998, 0.65670701430134171, 0.12471215633786789, -0.20757200300318246]
    q32: [-0.20757200300318246, -0.8606269978422284, 0.51077431854282418, -0.69149338632983104, -1.5, -1.3696291819941036]
    q41: [0.90183881265008592, 1.258394056554851, 3.6131249156316249e-21, 0, 3.705769144237564e-22, 0.070750811756186818]
    q42: [0.070750811756186818, 0.2151619868309208, 1.8, 1.0436777603807168, 1.8, 0.90183881265008592]
properties:
  dtheta_plus: 0.60996413643198077
  step_length: 0.55000000000000016
  step_height: 0.10000000000000001
  step_duration: 1.4754043826166343
  speed: 0.3727791556539729
  max_abs_torque: 88.122378947205704
  min_normal_force_mg: 0.86783480578964245
  max_friction_ratio: 0.39259328343822586
  swing_clearance_mid: 0.22792235986224921
  cost_of_transport: 0.55951565692560801
  torque_cost: 5562.8148786964439
  zero_dynamics_eigenvalue: 0.43592483192758252
  impact_friction_ratio: 0.12017887871965077
  liftoff_velocity: 0.11699337573867888
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5562.81
  max_constraint_violation: 1.83937e-06
  feasible: true
  evaluations: 7184
  seconds: 1.92873
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -1.83937e-06
  constraint.eigenvalue: -0.464075
  constraint.phase_velocity: -1.56872
  constraint.torque_q31: -0.778112
  constraint.torque_q32: -0.840979
  constraint.torque_q41: -0.654863
  constraint.torque_q42: -0.977421
  constraint.normal_force: -0.667834
  constraint.friction+: -0.207979
  constraint.friction-: -0.17699
  constraint.clearance: -4.76369e-12
  constraint.corner_current_back: -3.11378
  constraint.corner_target_near: -0.611515
  constraint.clearance_mid: -3.55845
  constraint.swing_descent: -13.7079
  constraint.impact_friction+: -0.615748
  constraint.impact_friction-: -0.377108
  constraint.liftoff: -0.135801
