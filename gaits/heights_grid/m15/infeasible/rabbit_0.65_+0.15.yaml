format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.57663422550517285
  theta_minus: 0.32594617515658225
bezier:
  degree: 5
  coefficients:
    q31: [-1.5464288377982209, -2.0093125140405883, -0.36319624277820384, 0.020404168360655145, -0.61887918107234041, -0.26589637150313361]
    q32: [-0.26589637150313361, 0.10450036960344083, 1.4886662721603714, -1.5, -1.5, -1.5464288377982209]
    q41: [0.88288660818868314, 1.5191073537193618, 0, 0, 0.88183696660687305, 0.12698247692201858]
    q42: [0.12698247692201858, -0.84519056874430298, 1.8, 1.8, 1.0455490243057808, 0.88288660818868314]
properties:
  dtheta_plus: 0.57284475231566701
  step_length: 0.64999999999999991
  step_height: 0.14999999999999999
  step_duration: 774715.18650741142
  speed: 8.3901801761540868e-07
  max_abs_torque: 70.189715317770862
  min_normal_force_mg: 0.98268290439440575
  max_friction_ratio: 0.43205664586314591
  swing_clearance_mid: 0.21614334796628656
  cost_of_transport: 0.55457374098169321
  torque_cost: 2606716858.4076996
  zero_dynamics_eigenvalue: 0.46473557793414105
  impact_friction_ratio: 0.44590044657500905
  liftoff_velocity: 0.03252342940706604
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6.90827e+08
  max_constraint_violation: 8.66851
  feasible: false
  evaluations: 1549
  seconds: 0.272545
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -0.396896
  constraint.eigenvalue: -0.435264
  constraint.phase_velocity: 8.66851
  constraint.torque_q31: -0.284148
  constraint.torque_q32: -0.489454
  constraint.torque_q41: -0.0773696
  constraint.torque_q42: -0.880302
  constraint.normal_force: -0.604499
  constraint.friction+: -0.222681
  constraint.friction-: 0.142202
  constraint.torso: 5.30463e-05
  constraint.reach: -0.4
  constraint.clearance: 0.097481
  constraint.corner_current_back: -2.71184
  constraint.corner_target_near: 0.103437
  constraint.clearance_mid: -3.32287
  constraint.swing_descent: -3.52854
  constraint.impact_friction+: -0.863907
  constraint.impact_friction-: -0.0494101
  constraint.liftoff: -0.0431705
  constraint.speed_min: 0.999993
