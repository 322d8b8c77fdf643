format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4293663848508022
  theta_minus: 0.3599889159191621
bezier:
  degree: 5
  coefficients:
    q31: [-1.2058246545655462, -1.4956437713210846, -0.90683390266470487, 0.63051886374200716, -0.45567562146535051, -0.19906277185530147]
    q32: [-0.19906277185530147, -0.055283779425469248, -0.40705686230944471, -0.55631601332876801, -1.5, -1.2058246545655462]
    q41: [0.58341545111975102, 0.97849652466421611, 0, 0, 0.51580324523872767, 0.14860228723919003]
    q42: [0.14860228723919003, -0.33821817310967006, 1.8, 1.5132120038954588, 1.2755757296802415, 0.58341545111975102]
properties:
  dtheta_plus: 1.0000927685844567
  step_length: 0.59999999999999998
  step_height: 0.050000000000000003
  step_duration: 1.2618620539700329
  speed: 0.475487790533282
  max_abs_torque: 60.084635381554264
  min_normal_force_mg: 0.72440827487749726
  max_friction_ratio: 0.47300083073090898
  swing_clearance_mid: 0.16065868079904516
  cost_of_transport: 0.274052502597602
  torque_cost: 2098.3248561670248
  zero_dynamics_eigenvalue: 0.50431073677866356
  impact_friction_ratio: 0.32616284476336288
  liftoff_velocity: 0.2394880826672548
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2098.32
  max_constraint_violation: 1.06573e-06
  feasible: true
  evaluations: 3366
  seconds: 0.552362
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -1.06573e-06
  constraint.eigenvalue: -0.395689
  constraint.phase_velocity: -2.33595
  constraint.torque_q31: -0.840048
  constraint.torque_q32: -0.96767
  constraint.torque_q41: -0.910763
  constraint.torque_q42: -0.976908
  constraint.normal_force: -0.524408
  constraint.friction+: -0.0195583
  constraint.friction-: -0.190708
  constraint.torso: -9.50012e-11
  constraint.reach: -0.4
  constraint.clearance: 6.37917e-11
  constraint.corner_current_back: -2.72349
  constraint.corner_target_near: 1.13379e-10
  constraint.clearance_mid: -2.21317
  constraint.swing_descent: -6.4155
  constraint.impact_friction+: -0.78544
  constraint.impact_friction-: -0.165268
  constraint.liftoff: -0.163479
  constraint.speed_min: -0.584976
