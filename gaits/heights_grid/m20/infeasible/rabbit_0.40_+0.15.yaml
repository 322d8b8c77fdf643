format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.48568534718294709
  theta_minus: 0.077899950967513204
bezier:
  degree: 5
  coefficients:
    q31: [-1.1485334357197858, -2.2057824117700049, -0.032487158445546727, -1.5, 0.3551511619185509, -0.2775003520842228]
    q32: [-0.2775003520842228, -1.4805629471882538, 1.5, -1.4798442209028992, -1.5, -1.1485334357197858]
    q41: [0.87510594425049781, 1.0174497198987462, 0, 4.5693610602806815e-07, 0, 0.26021037328029228]
    q42: [0.26021037328029228, 0.67650685495765239, 1.7999999999999163, 1.7999999871144905, 1.7999999999211187, 0.87510594425049781]
properties:
  dtheta_plus: 0
  step_length: 0.39999999999999997
  step_height: 0.14999999999999999
  step_duration: 563585.2981504607
  speed: 7.0974172199433727e-07
  max_abs_torque: 76.273372704525087
  min_normal_force_mg: 1.2539123007562587
  max_friction_ratio: 0.28883183277445551
  swing_clearance_mid: 0.37340629058478403
  cost_of_transport: 0.79358008510471989
  torque_cost: 3209324961.696661
  zero_dynamics_eigenvalue: 0.54530213808055983
  impact_friction_ratio: 0.061445894555641943
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 211135
  max_constraint_violation: 45.973
  feasible: false
  evaluations: 1112
  seconds: 0.206982
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -0.738487
  constraint.eigenvalue: -0.354698
  constraint.phase_velocity: -4.03138
  constraint.torque_q31: 45.973
  constraint.torque_q32: 23.861
  constraint.torque_q41: 9.97686
  constraint.torque_q42: 1.66879
  constraint.normal_force: 2.51949
  constraint.friction+: 1.13758
  constraint.friction-: 5.1353
  constraint.torso: 0.0605802
  constraint.reach: -0.218961
  constraint.clearance: 0.119247
  constraint.corner_current_back: -4.31371
  constraint.corner_target_near: -1.27996
  constraint.clearance_mid: -6.46813
  constraint.swing_descent: -28.2445
  constraint.impact_friction+: -0.437729
  constraint.impact_friction-: -0.560389
  constraint.liftoff: -0.257334
  constraint.speed_min: -1.97505
