format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.44138769316214188
  theta_minus: 0.34439503342724509
bezier:
  degree: 5
  coefficients:
    q31: [-1.3193848980460054, -2.1325814283932627, -0.85227863772847112, 0.84209607577139389, 0.40958099439975937, -0.060299066106974414]
    q32: [-0.060299066106974414, -0.7933308226629433, 1.4999999941310909, -1.5, -1.4999999965742836, -1.3193848980460054]
    q41: [1.2, 1.6605768886112955, 2.4696935742438813e-08, 0.53481322214383598, 4.1778202367512028e-08, 0.25339378930071138]
    q42: [0.25339378930071138, 0.6105078785072493, 1.7999999958829653, 1.7999999965661337, 1.8, 1.2]
properties:
  dtheta_plus: 0.57798848055490981
  step_length: 0.55000000000000016
  step_height: 0.14999999999999999
  step_duration: 341816.60400077602
  speed: 1.6090499804940767e-06
  max_abs_torque: 143.54307999834674
  min_normal_force_mg: 0.88235921279412066
  max_friction_ratio: 0.42695324905546167
  swing_clearance_mid: 0.25042403978604266
  cost_of_transport: 1.07584961069822
  torque_cost: 2983045187.2065926
  zero_dynamics_eigenvalue: 0.39240655497045984
  impact_friction_ratio: 0.15121911068960944
  liftoff_velocity: 0.062483837867038178
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 17689.4
  max_constraint_violation: 0.0918409
  feasible: false
  evaluations: 2851
  seconds: 0.495333
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.15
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
  constraint.periodicity: -0.0593619
  constraint.eigenvalue: -0.507593
  constraint.phase_velocity: 0.0918409
  constraint.torque_q31: -0.253605
  constraint.torque_q32: -0.750219
  constraint.torque_q41: 8.61648e-06
  constraint.torque_q42: -0.968019
  constraint.normal_force: -0.503304
  constraint.friction+: -0.152376
  constraint.friction-: 0.000231866
  constraint.torso: 2.27682e-05
  constraint.reach: 6.09309e-07
  constraint.clearance: 0.0113034
  constraint.corner_current_back: -4.38743
  constraint.corner_target_near: -3.2371
  constraint.clearance_mid: -4.00848
  constraint.swing_descent: -17.0803
  constraint.impact_friction+: -0.34486
  constraint.impact_friction-: -0.643899
  constraint.liftoff: -0.0786465
  constraint.speed_min: -0.117246
