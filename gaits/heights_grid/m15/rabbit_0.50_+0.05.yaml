format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36248859902720681
  theta_minus: 0.28952331287134603
bezier:
  degree: 5
  coefficients:
    q31: [-0.99650448167276084, -1.1993329421594716, -0.43383713278618075, 0.39113300413894247, -0.13463001025922317, -0.080769047978427544]
    q32: [-0.080769047978427544, -0.29458104614413283, -0.091881871441831964, -0.79010803965214405, -1.5, -0.99650448167276084]
    q41: [0.58351309785655359, 0.74741533317961151, 0, 0, 0, 0.056066054264992796]
    q42: [0.056066054264992796, 0.2182483050887063, 1.8, 1.7999999999999921, 1.8, 0.58351309785655359]
properties:
  dtheta_plus: 0.73857479703701245
  step_length: 0.50000000000000011
  step_height: 0.050000000000000003
  step_duration: 1.3067035207124207
  speed: 0.38264226894207637
  max_abs_torque: 61.94160970842028
  min_normal_force_mg: 0.9584863882940956
  max_friction_ratio: 0.40155463887412762
  swing_clearance_mid: 0.2266181750544225
  cost_of_transport: 0.33302683170338793
  torque_cost: 2335.1200281116876
  zero_dynamics_eigenvalue: 0.53156215079990121
  impact_friction_ratio: 0.29082604021107417
  liftoff_velocity: 0.26397740595785263
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2335.11
  max_constraint_violation: 2.6271e-06
  feasible: true
  evaluations: 1006
  seconds: 0.160595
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
  constraint.periodicity: -2.6271e-06
  constraint.eigenvalue: -0.368438
  constraint.phase_velocity: -0.927237
  constraint.torque_q31: -0.830186
  constraint.torque_q32: -0.956162
  constraint.torque_q41: -0.901417
  constraint.torque_q42: -0.981167
  constraint.normal_force: -0.758485
  constraint.friction+: -0.0943581
  constraint.friction-: -0.404675
  constraint.torso: -0.296319
  constraint.reach: -0.4
  constraint.clearance: -1.71919e-09
  constraint.corner_current_back: -4.29914
  constraint.corner_target_near: -2.86264e-10
  constraint.clearance_mid: -3.53236
  constraint.swing_descent: -10.1931
  constraint.impact_friction+: -0.759364
  constraint.impact_friction-: -0.200852
  constraint.liftoff: -0.22452
  constraint.speed_min: -0.275505
