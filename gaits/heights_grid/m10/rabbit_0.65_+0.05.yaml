format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50302478386707661
  theta_minus: 0.34418447349018844
bezier:
  degree: 5
  coefficients:
    q31: [-1.1856486796480104, -1.2267951167353217, -0.57652899485228837, -0.38212701621563933, -0.96534145209108346, -0.35640570427163021]
    q32: [-0.35640570427163021, 0.20200019692529969, -0.20914148045851838, -1.4753468427666765, -1.4999999999999993, -1.1856486796480104]
    q41: [0.24633365253902476, 0.78741734547100262, 5.5108175306601594e-17, 0, 0.83082820174301131, 0.28226621650079459]
    q42: [0.28226621650079459, -0.43540169477814833, 1.7999999999999998, 1.2482100592440946, 0.23900996265972635, 0.24633365253902476]
properties:
  dtheta_plus: 1.6478323041760361
  step_length: 0.64999999999999991
  step_height: 0.050000000000000003
  step_duration: 0.95324594087355663
  speed: 0.68188069010221908
  max_abs_torque: 116.49541253099535
  min_normal_force_mg: 0.84857413930982228
  max_friction_ratio: 0.4999848086277483
  swing_clearance_mid: 0.086755065025702571
  cost_of_transport: 0.3520729959509793
  torque_cost: 2419.0567565897668
  zero_dynamics_eigenvalue: 0.78264229892637482
  impact_friction_ratio: 0.41909110028240337
  liftoff_velocity: 0.39734882691630602
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2419.04
  max_constraint_violation: 8.0281e-06
  feasible: true
  evaluations: 562
  seconds: 0.134563
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.05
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
  constraint.periodicity: -8.0281e-06
  constraint.eigenvalue: -0.117358
  constraint.phase_velocity: -5.85615
  constraint.torque_q31: -0.396811
  constraint.torque_q32: -0.917375
  constraint.torque_q41: -0.918262
  constraint.torque_q42: -0.929377
  constraint.normal_force: -0.648564
  constraint.friction+: -0.128065
  constraint.friction-: -7.49645e-06
  constraint.torso: -1.30246e-06
  constraint.clearance: -6.64138e-07
  constraint.corner_current_back: -1.12148
  constraint.corner_target_near: -8.17745e-06
  constraint.clearance_mid: -0.735101
  constraint.swing_descent: -3.39073
  constraint.impact_friction+: -0.84766
  constraint.impact_friction-: -0.0746207
  constraint.liftoff: -0.17612
  constraint.speed_min: -1.2731
