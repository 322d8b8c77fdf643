format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.54285326452606741
  theta_minus: 0.26647933535562163
bezier:
  degree: 5
  coefficients:
    q31: [-1.3318105596909966, -2.528109981316776, -0.46179081247218517, -0.7592532806921054, 0.66494469565691183, -0.05151511446341267]
    q32: [-0.05151511446341267, -1.1716883999723708, 1.4999999999984264, -1.5, -1.5, -1.3318105596909966]
    q41: [1.2000012, 1.6697921605775361, 0, 1.8, 0, 0.25807550930821016]
    q42: [0.25807550930821016, 0.63229834801600338, 1.7999999999978422, 1.7999999999981873, 1.7999999999516925, 1.2000012]
properties:
  dtheta_plus: 0.038210521475524964
  step_length: 0.54999999999999993
  step_height: 0.20000000000000001
  step_duration: 807983.74236360018
  speed: 6.8070676569689549e-07
  max_abs_torque: 90.168351197389015
  min_normal_force_mg: 1.009962097778627
  max_friction_ratio: 0.40985633281871248
  swing_clearance_mid: 0.20624140263391411
  cost_of_transport: 0.9579562728025145
  torque_cost: 7978675861.5691433
  zero_dynamics_eigenvalue: 0.39948169473712536
  impact_friction_ratio: 0.15672999978287736
  liftoff_velocity: 0.0053534466318236884
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 23087.3
  max_constraint_violation: 0.598083
  feasible: false
  evaluations: 1677
  seconds: 0.319404
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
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
  constraint.periodicity: -0.598083
  constraint.eigenvalue: -0.500518
  constraint.phase_velocity: 0.278405
  constraint.torque_q31: -1.37942e-05
  constraint.torque_q32: -0.679158
  constraint.torque_q41: -0.274125
  constraint.torque_q42: -0.979442
  constraint.normal_force: -0.67835
  constraint.friction+: -0.127452
  constraint.friction-: -6.3636e-07
  constraint.torso: 0.0590687
  constraint.reach: 2.40188e-07
  constraint.clearance: 0.140805
  constraint.corner_current_back: -3.60058
  constraint.corner_target_near: -2.5385
  constraint.clearance_mid: -3.12483
  constraint.swing_descent: -22.0607
  constraint.impact_friction+: -0.33913
  constraint.impact_friction-: -0.64881
  constraint.liftoff: -0.099201
  constraint.speed_min: -0.100047
