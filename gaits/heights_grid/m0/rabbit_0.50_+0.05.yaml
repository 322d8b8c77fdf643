format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35087682416302246
  theta_minus: 0.303642843729728
bezier:
  degree: 5
  coefficients:
    q31: [-1.0942520346412152, -1.2822669747903364, -0.74812216837818046, 0.58871918674097057, -0.13739744418894614, -0.15407699271769476]
    q32: [-0.15407699271769476, -0.39752585764235504, -0.75648618242033427, -0.51415624495778811, -1.4999999999999991, -1.0942520346412152]
    q41: [0.64159348398238436, 0.73467060862033851, 1.9940495706286342e-16, 2.0041840906772426e-22, 3.7435265769750047e-16, 0.07028273592084415]
    q42: [0.07028273592084415, 0.23567739424312856, 1.799999999999994, 1.8, 1.8, 0.64159348398238436]
properties:
  dtheta_plus: 0.80029259050810453
  step_length: 0.49999999999999989
  step_height: 0.050000000000000003
  step_duration: 1.1887653460887653
  speed: 0.42060445456715462
  max_abs_torque: 41.365840362221391
  min_normal_force_mg: 0.52814780670952843
  max_friction_ratio: 0.49999993903377876
  swing_clearance_mid: 0.21733466479316033
  cost_of_transport: 0.24572749543581529
  torque_cost: 1090.8047534333193
  zero_dynamics_eigenvalue: 0.46587744591857205
  impact_friction_ratio: 0.28945949908660623
  liftoff_velocity: 0.31813783308282195
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1090.8
  max_constraint_violation: 2.77399e-06
  feasible: true
  evaluations: 734
  seconds: 0.116618
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.05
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
  constraint.periodicity: -2.77399e-06
  constraint.eigenvalue: -0.434123
  constraint.phase_velocity: -2.35544
  constraint.torque_q31: -0.924339
  constraint.torque_q32: -0.958631
  constraint.torque_q41: -0.947144
  constraint.torque_q42: -0.98534
  constraint.normal_force: -0.328147
  constraint.friction+: 3.47591e-07
  constraint.friction-: -0.301609
  constraint.torso: -0.102301
  constraint.reach: -0.4
  constraint.clearance: -2.08165e-10
  constraint.corner_current_back: -4.25687
  constraint.corner_target_near: -2.00032e-11
  constraint.clearance_mid: -3.34669
  constraint.swing_descent: -10.7277
  constraint.impact_friction+: -0.758329
  constraint.impact_friction-: -0.202238
  constraint.liftoff: -0.268895
  constraint.speed_min: -0.402044
