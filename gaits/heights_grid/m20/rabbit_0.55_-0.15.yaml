format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15376837473916122
  theta_minus: 0.58957952470209707
bezier:
  degree: 5
  coefficients:
    q31: [-0.12059566019444562, 0.097925321309065338, 0.012464643970608319, 0.28528071406627803, 0.32787152140876613, 0.40048433564201125]
    q32: [0.40048433564201125, 0.27187246972420276, -0.4912916338015525, -0.65079802956324884, -0.48283850730404815, -0.12059566019444562]
    q41: [0.11257407719884813, -0.067013425842583324, 2.0075295720563495e-17, 6.4530393045154545e-17, 0.3198809381670184, 0.55710988440845099]
    q42: [0.55710988440845099, 0.97973633209006072, 1.8, 1.8, 1.2165222228953358, 0.11257407719884813]
properties:
  dtheta_plus: 1.0982955726019239
  step_length: 0.55000000000000004
  step_height: -0.14999999999999999
  step_duration: 0.61699522419140507
  speed: 0.89141694851981268
  max_abs_torque: 33.356872194066092
  min_normal_force_mg: 0.1986849782918472
  max_friction_ratio: 0.35590871648839761
  swing_clearance_mid: 0.23498784948872126
  cost_of_transport: 0.2148012618958558
  torque_cost: 146.49613083176587
  zero_dynamics_eigenvalue: 0.31717866849211845
  impact_friction_ratio: 0.23221382521277117
  liftoff_velocity: 0.77357359819764138
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 146.495
  max_constraint_violation: 8.69115e-06
  feasible: true
  evaluations: 614
  seconds: 0.099795
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -8.69115e-06
  constraint.eigenvalue: -0.582821
  constraint.phase_velocity: -15.9757
  constraint.torque_q31: -0.996917
  constraint.torque_q32: -0.991636
  constraint.torque_q41: -0.990468
  constraint.torque_q42: -0.950547
  constraint.normal_force: 7.26814e-06
  constraint.friction+: -0.0569406
  constraint.friction-: -0.137427
  constraint.torso: -0.8509
  constraint.reach: -0.4
  constraint.clearance: -3.98143e-07
  constraint.corner_previous_front: -0.0790363
  constraint.corner_current_front: -3.74394
  constraint.clearance_mid: -3.69976
  constraint.swing_descent: -4.47517
  constraint.impact_friction+: -0.713236
  constraint.impact_friction-: -0.260846
  constraint.liftoff: -0.30636
  constraint.speed_min: -1.97141
