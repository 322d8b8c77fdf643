format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17469731086576201
  theta_minus: 0.62738887336066274
bezier:
  degree: 5
  coefficients:
    q31: [-0.1753744432997249, 0.058603095817479633, 0.1377278039228689, 0.24511426390639923, 0.38575997744304297, 0.50365882934628081]
    q32: [0.50365882934628081, 0.39755056487491319, -0.1581688117151209, -0.74287761016243403, -0.54826494027240058, -0.1753744432997249]
    q41: [0.1320848661730171, -0.03696387742278584, 3.9571261713352776e-18, 0, 0.18837167688609316, 0.37819068933385519]
    q42: [0.37819068933385519, 0.78576370383509531, 1.8, 1.8, 1.2391867139404018, 0.1320848661730171]
properties:
  dtheta_plus: 1.2443290422808679
  step_length: 0.59999999999999987
  step_height: -0.14999999999999999
  step_duration: 0.61451859957396615
  speed: 0.97637402743540758
  max_abs_torque: 33.304599901507068
  min_normal_force_mg: 0.19820582089701161
  max_friction_ratio: 0.48203770195832651
  swing_clearance_mid: 0.23970259916967079
  cost_of_transport: 0.17665082635260904
  torque_cost: 106.9084390742704
  zero_dynamics_eigenvalue: 0.32295157891404541
  impact_friction_ratio: 0.27939924072492928
  liftoff_velocity: 0.78787877129723527
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 106.908
  max_constraint_violation: 6.95767e-06
  feasible: true
  evaluations: 511
  seconds: 0.0828484
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.15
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
  constraint.periodicity: -6.63118e-06
  constraint.eigenvalue: -0.577048
  constraint.phase_velocity: -21.2186
  constraint.torque_q31: -0.996526
  constraint.torque_q32: -0.993977
  constraint.torque_q41: -0.998913
  constraint.torque_q42: -0.950702
  constraint.normal_force: 6.95767e-06
  constraint.friction+: -0.00427326
  constraint.friction-: -0.166302
  constraint.torso: -0.891058
  constraint.reach: -0.4
  constraint.clearance: -3.43531e-07
  constraint.corner_previous_front: -0.138163
  constraint.corner_current_front: -3.6432
  constraint.clearance_mid: -3.79405
  constraint.swing_descent: -4.11123
  constraint.impact_friction+: -0.75065
  constraint.impact_friction-: -0.212464
  constraint.liftoff: -0.297465
  constraint.speed_min: -2.2546
