format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.5729108708734183
  theta_minus: 0.017983676296000339
bezier:
  degree: 5
  coefficients:
    q31: [-1.3186182198458862, -2.392822185626855, -0.39958504386643062, -0.077424917760241144, 0.41779219303593418, -0.32413510605903162]
    q32: [-0.32413510605903162, -1.47128923155411, 1.4999999977922485, -1.4999996162175939, -1.4999999974783127, -1.3186182198458862]
    q41: [0.95004052838955955, 1.0495722989454812, 0, 0, 0, 0.14286339515468749]
    q42: [0.14286339515468749, 0.35546417415387577, 1.8, 1.8, 1.8, 0.95004052838955955]
properties:
  dtheta_plus: 0
  step_length: 0.40000000000000002
  step_height: 0.20000000000000001
  step_duration: 590894.54716942064
  speed: 6.7693973809054706e-07
  max_abs_torque: 270.17716298181051
  min_normal_force_mg: -0.15750777575089384
  max_friction_ratio: 74.777678109602675
  swing_clearance_mid: 0.21777279417093576
  cost_of_transport: 2.7282676604009022
  torque_cost: 26747619628.017445
  zero_dynamics_eigenvalue: 0.51318671623486223
  impact_friction_ratio: 0.024455363301055799
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.56108e+10
  max_constraint_violation: 621.374
  feasible: false
  evaluations: 557
  seconds: 0.164486
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -1.52342
  constraint.eigenvalue: -0.386813
  constraint.phase_velocity: 621.374
  constraint.torque_q31: 2.05738
  constraint.torque_q32: 0.19965
  constraint.torque_q41: -0.241962
  constraint.torque_q42: -0.962759
  constraint.normal_force: 0.317739
  constraint.friction+: -0.38859
  constraint.friction-: 1.00438
  constraint.torso: 0.133687
  constraint.clearance: 0.25674
  constraint.corner_current_back: -4.59101
  constraint.corner_target_near: -2.40101
  constraint.clearance_mid: -3.35546
  constraint.swing_descent: -28.3325
  constraint.impact_friction+: -0.475402
  constraint.impact_friction-: -0.524299
  constraint.liftoff: -0.245333
  constraint.speed_min: 0.999997
