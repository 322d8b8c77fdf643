format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10873944196052177
  theta_minus: 0.45305552928309317
bezier:
  degree: 5
  coefficients:
    q31: [-0.071415454323343064, 0.14859979187294323, -0.038077672808547923, 0.21591125508341469, 0.11612309809123672, 0.091323995538728248]
    q32: [0.091323995538728248, -0.016597057744159274, -0.77252971239766843, -0.53992592683006257, -0.34224141909629407, -0.071415454323343064]
    q41: [0.12723881319841671, -0.11437840340452046, 0, 0.2064872265310099, 0.63210965093049465, 0.92534985596150399]
    q42: [0.92534985596150399, 1.2862961005324702, 1.8, 1.7999999999999998, 1.0044216004559328, 0.12723881319841671]
properties:
  dtheta_plus: 0.78073904179126152
  step_length: 0.40000000000000002
  step_height: -0.14999999999999999
  step_duration: 0.63567209140956238
  speed: 0.62925524874471916
  max_abs_torque: 19.338029079877728
  min_normal_force_mg: 0.19785734235572616
  max_friction_ratio: 0.25142157294441686
  swing_clearance_mid: 0.22629298715789031
  cost_of_transport: 0.26536201977441903
  torque_cost: 187.75853271864722
  zero_dynamics_eigenvalue: 0.27902079039862865
  impact_friction_ratio: 0.17644278766617655
  liftoff_velocity: 0.69931154880863078
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 187.759
  max_constraint_violation: 1.76895e-06
  feasible: true
  evaluations: 732
  seconds: 0.118787
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: 3.28601e-07
  constraint.eigenvalue: -0.620979
  constraint.phase_velocity: -6.68374
  constraint.torque_q31: -0.997078
  constraint.torque_q32: -0.988443
  constraint.torque_q41: -0.989105
  constraint.torque_q42: -0.98338
  constraint.normal_force: 1.76895e-06
  constraint.friction+: -0.0830679
  constraint.friction-: -0.110459
  constraint.torso: -0.831761
  constraint.reach: -0.4
  constraint.clearance: -2.19954e-09
  constraint.corner_previous_front: -0.10062
  constraint.corner_current_front: -3.53796
  constraint.clearance_mid: -3.52586
  constraint.swing_descent: -6.92999
  constraint.impact_friction+: -0.666153
  constraint.impact_friction-: -0.318635
  constraint.liftoff: -0.337393
  constraint.speed_min: -1.09752
