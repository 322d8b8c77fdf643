format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.53253030066937701
  theta_minus: 0.21111952997518899
bezier:
  degree: 5
  coefficients:
    q31: [-1.345416015826794, -2.5379634906764461, -0.053956168337887384, -1.1174751839301642, 0.6048628005818657, -0.18712628323355487]
    q32: [-0.18712628323355487, -1.4147105201004497, 1.368025912618748, -1.5, -1.5, -1.345416015826794]
    q41: [1.2000012, 1.6053972954616567, 6.6763519483399356e-13, 1.8, 0, 0.37072139610265331]
    q42: [0.37072139610265331, 0.88676961232047058, 1.7999999999998268, 1.7999999999999605, 1.7999999999977738, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.49999999999999989
  step_height: 0.20000000000000001
  step_duration: 743649.83064456261
  speed: 6.7235946193468786e-07
  max_abs_torque: 66.953778745448631
  min_normal_force_mg: 0.62780147837383504
  max_friction_ratio: 0.51256590799525426
  swing_clearance_mid: 0.19744535611846517
  cost_of_transport: 0.76413635160426452
  torque_cost: 4280370194.2411094
  zero_dynamics_eigenvalue: 0.36568620239207356
  impact_friction_ratio: 0.17504451108219357
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 13987.7
  max_constraint_violation: 0.681707
  feasible: false
  evaluations: 821
  seconds: 0.166455
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.5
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
  constraint.periodicity: -0.681707
  constraint.eigenvalue: -0.534314
  constraint.phase_velocity: 0.151141
  constraint.torque_q31: -0.0635319
  constraint.torque_q32: -0.602032
  constraint.torque_q41: -0.571129
  constraint.torque_q42: -0.970316
  constraint.normal_force: -0.199404
  constraint.friction+: 0.236692
  constraint.friction-: 0.000594955
  constraint.torso: 0.00358958
  constraint.reach: 0.000188838
  constraint.clearance: 0.139712
  constraint.corner_current_back: -3.71611
  constraint.corner_target_near: -2.26001
  constraint.clearance_mid: -2.94891
  constraint.swing_descent: -24.0419
  constraint.impact_friction+: -0.320089
  constraint.impact_friction-: -0.664934
  constraint.liftoff: -0.167934
  constraint.speed_min: -0.138394
