format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10051755783611094
  theta_minus: 0.30683165700121268
bezier:
  degree: 5
  coefficients:
    q31: [-0.055060637921651903, 0.12278987538294368, 0.074532641230774868, 0.23890321354184169, 0.071900272182897754, -0.0062060419806854866]
    q32: [-0.0062060419806854866, -0.1421397932009581, -0.59240012093911254, -0.52176950282585499, -0.25233476274041522, -0.055060637921651903]
    q41: [0.13751566320710451, -0.066254814627384723, 5.0070235094569829e-19, 0.05384956927315733, 0.53286456895229151, 0.85450490099981891]
    q42: [0.85450490099981891, 1.2388623020953555, 1.8, 1.7098093266035721, 0.77872123305048613, 0.13751566320710451]
properties:
  dtheta_plus: 0.65859613527095506
  step_length: 0.29999999999999988
  step_height: -0.10000000000000001
  step_duration: 0.59409190283744817
  speed: 0.5049723764406937
  max_abs_torque: 18.594218431976223
  min_normal_force_mg: 0.19883788015269177
  max_friction_ratio: 0.26120671758186631
  swing_clearance_mid: 0.20895410365162193
  cost_of_transport: 0.18899495464230393
  torque_cost: 95.912319426856129
  zero_dynamics_eigenvalue: 0.34295354238720638
  impact_friction_ratio: 0.18180687413544799
  liftoff_velocity: 0.69850957552073645
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, height -0.1 m, degree 5, started from rabbit_0.30_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 95.9119
  max_constraint_violation: 3.96909e-06
  feasible: true
  evaluations: 1046
  seconds: 0.167659
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -3.96909e-06
  constraint.eigenvalue: -0.557046
  constraint.phase_velocity: -4.84915
  constraint.torque_q31: -0.999054
  constraint.torque_q32: -0.996601
  constraint.torque_q41: -0.984634
  constraint.torque_q42: -0.996891
  constraint.normal_force: 1.18487e-06
  constraint.friction+: -0.0635817
  constraint.friction-: -0.136084
  constraint.torso: -0.809642
  constraint.reach: -0.4
  constraint.clearance: -2.11088e-09
  constraint.corner_previous_front: -0.327819
  constraint.corner_current_front: -2.53268
  constraint.clearance_mid: -3.17908
  constraint.swing_descent: -8.36458
  constraint.impact_friction+: -0.670811
  constraint.impact_friction-: -0.313061
  constraint.liftoff: -0.484102
  constraint.speed_min: -0.683247
