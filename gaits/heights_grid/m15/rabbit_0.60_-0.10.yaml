format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22664107472566578
  theta_minus: 0.55556142789165253
bezier:
  degree: 5
  coefficients:
    q31: [-0.25865404300822925, -0.025030470566736102, 0.080622370455600278, 0.12866511378245962, 0.35552428119122226, 0.51584528651738981]
    q32: [0.51584528651738981, 0.41348015333350541, -0.13245815971082153, -0.84756453992744518, -0.69533633679952278, -0.25865404300822925]
    q41: [0.13944893885073278, -0.033867825984034622, 0, 0, 0, 0.15485528503413126]
    q42: [0.15485528503413126, 0.56816649547632769, 1.7999999999999967, 1.8, 1.2775006192993932, 0.13944893885073278]
properties:
  dtheta_plus: 1.2185302802875355
  step_length: 0.59999999999999987
  step_height: -0.10000000000000001
  step_duration: 0.69999749070748019
  speed: 0.8571459297569568
  max_abs_torque: 25.181837259264597
  min_normal_force_mg: 0.32084422528392847
  max_friction_ratio: 0.50002745472158527
  swing_clearance_mid: 0.23256270827192205
  cost_of_transport: 0.16758952341508673
  torque_cost: 108.6855096232123
  zero_dynamics_eigenvalue: 0.38724931678828228
  impact_friction_ratio: 0.32694909038714282
  liftoff_velocity: 0.7125717546980872
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 108.686
  max_constraint_violation: 8.83579e-06
  feasible: true
  evaluations: 665
  seconds: 0.106561
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.1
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
  constraint.periodicity: 6.45147e-07
  constraint.eigenvalue: -0.512751
  constraint.phase_velocity: -14.5543
  constraint.torque_q31: -0.994642
  constraint.torque_q32: -0.993821
  constraint.torque_q41: -0.999251
  constraint.torque_q42: -0.971817
  constraint.normal_force: -0.120845
  constraint.friction+: 8.83579e-06
  constraint.friction-: -0.320853
  constraint.torso: -0.921367
  constraint.reach: -0.4
  constraint.clearance: 9.77564e-07
  constraint.corner_previous_front: -0.309836
  constraint.corner_current_front: -3.49518
  constraint.clearance_mid: -3.65125
  constraint.swing_descent: -2.99324
  constraint.impact_friction+: -0.786005
  constraint.impact_friction-: -0.164483
  constraint.liftoff: -0.299841
  constraint.speed_min: -1.85715
