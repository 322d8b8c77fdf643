format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59440108601223063
  theta_minus: 0.35889184625826198
bezier:
  degree: 5
  coefficients:
    q31: [-1.5231097727718637, -2.2172065757102004, -1.1219469956583736, 0.17839346316475263, -0.37425482888728895, -0.042973667317773689]
    q32: [-0.042973667317773689, 0.23477123798212429, 1.4532941776145527, -1.4998104770665328, -1.3577610060005303, -1.5231097727718637]
    q41: [1.1999755421554514, 1.5682760013510357, 0.78155127987761741, 0.95638220275091379, 1.7030051090386993, 0.14628919578825647]
    q42: [0.14628919578825647, -1.455737001852131, 1.7999979049289323, 1.7999994712354794, 1.7998913529260032, 1.1999755421554514]
properties:
  dtheta_plus: 0.59064163396361169
  step_length: 0.65000000000000002
  step_height: 0.20000000000000001
  step_duration: 796000.0513214696
  speed: 8.1658286192433108e-07
  max_abs_torque: 120.25140857393339
  min_normal_force_mg: 0.69478383783151265
  max_friction_ratio: 0.49366653883898626
  swing_clearance_mid: 0.089022381249582117
  cost_of_transport: 1.0886698919685349
  torque_cost: 12721623031.386866
  zero_dynamics_eigenvalue: 0.48648091143561922
  impact_friction_ratio: 0.26176239263119139
  liftoff_velocity: 0.02302907327952685
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 29533.4
  max_constraint_violation: 0.314293
  feasible: false
  evaluations: 3935
  seconds: 0.714466
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.2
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
  constraint.periodicity: -0.314293
  constraint.eigenvalue: -0.413519
  constraint.phase_velocity: 0.105564
  constraint.torque_q31: 0.282857
  constraint.torque_q32: -0.546594
  constraint.torque_q41: -0.163126
  constraint.torque_q42: -0.927519
  constraint.normal_force: 0.0185856
  constraint.friction+: -0.00788084
  constraint.friction-: 0.0690114
  constraint.torso: 0.00937122
  constraint.reach: -0.4
  constraint.clearance: 0.0780776
  constraint.corner_current_back: -1.48116
  constraint.corner_target_near: -0.121955
  constraint.clearance_mid: -0.780448
  constraint.swing_descent: -8.79944
  constraint.impact_friction+: -0.736933
  constraint.impact_friction-: -0.230472
  constraint.liftoff: -0.0375429
  constraint.speed_min: -0.338348
