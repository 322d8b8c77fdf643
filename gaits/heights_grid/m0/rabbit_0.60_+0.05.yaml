format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40210895696930987
  theta_minus: 0.39441930438006945
bezier:
  degree: 5
  coefficients:
    q31: [-1.1970785582240278, -1.6999605730503942, -0.59420449681783816, 0.70366640756598209, 0.018257953727211406, -0.06647405268621509]
    q32: [-0.06647405268621509, -0.46506812475135723, -0.48126781178347439, -0.60507801198629874, -1.5, -1.1970785582240278]
    q41: [0.72558277490605416, 1.1102774194620983, 0, 3.8116482626443515e-21, 1.6940658945086007e-21, 0.057430286529187621]
    q42: [0.057430286529187621, 0.23203376182533303, 1.8, 1.6065980789857268, 1.8, 0.72558277490605416]
properties:
  dtheta_plus: 0.80821398027885472
  step_length: 0.59999999999999998
  step_height: 0.050000000000000003
  step_duration: 1.2401487199042522
  speed: 0.48381294144005887
  max_abs_torque: 52.30990082086953
  min_normal_force_mg: 0.49861136790265359
  max_friction_ratio: 0.4999991390847533
  swing_clearance_mid: 0.1960241395285553
  cost_of_transport: 0.28566219420939604
  torque_cost: 1624.0837995783277
  zero_dynamics_eigenvalue: 0.38735280423070045
  impact_friction_ratio: 0.27959377553203635
  liftoff_velocity: 0.23818682952760928
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1624.07
  max_constraint_violation: 6.27439e-06
  feasible: true
  evaluations: 4166
  seconds: 1.01964
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -6.27439e-06
  constraint.eigenvalue: -0.512647
  constraint.phase_velocity: -2.9507
  constraint.torque_q31: -0.878982
  constraint.torque_q32: -0.987564
  constraint.torque_q41: -0.938238
  constraint.torque_q42: -0.989848
  constraint.normal_force: -0.29861
  constraint.friction+: -3.27978e-08
  constraint.friction-: -0.285286
  constraint.torso: 6.39924e-07
  constraint.clearance: -2.61694e-07
  constraint.corner_current_back: -3.71663
  constraint.corner_target_near: -0.0872865
  constraint.clearance_mid: -2.92048
  constraint.swing_descent: -10.573
  constraint.impact_friction+: -0.7508
  constraint.impact_friction-: -0.212266
  constraint.liftoff: -0.182261
  constraint.speed_min: -0.612787
