format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18901904833282157
  theta_minus: 0.38818582806860369
bezier:
  degree: 5
  coefficients:
    q31: [-0.20725032829043488, 0.031907609300809298, 0.081564376014700166, 0.039960097211857108, 0.25497552474649937, 0.30630836114116755]
    q32: [0.30630836114116755, 0.19873184961849011, -0.27095610319310126, -0.92318616525443942, -0.58968077899641025, -0.20725032829043488]
    q41: [0.14218780956860308, -0.063139410828169401, 8.0220637549882666e-19, 0, 0.0063378833763128861, 0.26948018350824871]
    q42: [0.26948018350824871, 0.71195071132802401, 1.8, 1.8, 1.1058896898143666, 0.14218780956860308]
properties:
  dtheta_plus: 1.0742086689430821
  step_length: 0.44999999999999996
  step_height: -0.050000000000000003
  step_duration: 0.64441437773573962
  speed: 0.69830844181526819
  max_abs_torque: 16.74916617369837
  min_normal_force_mg: 0.29349150133484092
  max_friction_ratio: 0.50002765647251513
  swing_clearance_mid: 0.21541162017352056
  cost_of_transport: 0.1509827538436343
  torque_cost: 77.104404565292825
  zero_dynamics_eigenvalue: 0.49689886735291877
  impact_friction_ratio: 0.28379418136050455
  liftoff_velocity: 0.67772898296972373
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 77.1044
  max_constraint_violation: 8.04654e-06
  feasible: true
  evaluations: 884
  seconds: 0.16709
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.05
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
  constraint.periodicity: 4.52211e-07
  constraint.eigenvalue: -0.403101
  constraint.phase_velocity: -9.42612
  constraint.torque_q31: -0.996919
  constraint.torque_q32: -0.997386
  constraint.torque_q41: -0.999173
  constraint.torque_q42: -0.987532
  constraint.normal_force: -0.0934919
  constraint.friction+: 8.04654e-06
  constraint.friction-: -0.2935
  constraint.torso: -0.904184
  constraint.reach: -0.4
  constraint.clearance: 8.32401e-07
  constraint.corner_previous_front: -0.470109
  constraint.corner_current_front: -3.20508
  constraint.clearance_mid: -3.30823
  constraint.swing_descent: -3.29654
  constraint.impact_friction+: -0.754018
  constraint.impact_friction-: -0.207992
  constraint.liftoff: -0.376866
  constraint.speed_min: -1.32769
