format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12309780424802957
  theta_minus: 0.50108151113211163
bezier:
  degree: 5
  coefficients:
    q31: [-0.086153242495484131, 0.1331752930641294, -0.054765582441774589, 0.25446699651192983, 0.17976099833501655, 0.18360818666550083]
    q32: [0.18360818666550083, 0.068842317410862372, -0.75810525734826528, -0.5644048952479368, -0.38623023372254517, -0.086153242495484131]
    q41: [0.11777833210561217, -0.10221885429818733, 5.5465702619681713e-17, 0.12351784539025508, 0.54547388809503417, 0.82661410454392459]
    q42: [0.82661410454392459, 1.2084397470792168, 1.8, 1.8, 1.068020889312213, 0.11777833210561217]
properties:
  dtheta_plus: 0.87388702790931583
  step_length: 0.44999999999999996
  step_height: -0.14999999999999999
  step_duration: 0.63646946655151071
  speed: 0.70702527560068051
  max_abs_torque: 24.395701550998766
  min_normal_force_mg: 0.19582352732654837
  max_friction_ratio: 0.27875932367571871
  swing_clearance_mid: 0.22757441203922318
  cost_of_transport: 0.25053487803892094
  torque_cost: 183.0339932350708
  zero_dynamics_eigenvalue: 0.28934087375132472
  impact_friction_ratio: 0.19137465871870948
  liftoff_velocity: 0.7241031606280075
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 183.033
  max_constraint_violation: 8.61467e-06
  feasible: true
  evaluations: 766
  seconds: 0.142198
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -8.61467e-06
  constraint.eigenvalue: -0.610659
  constraint.phase_velocity: -8.71475
  constraint.torque_q31: -0.996896
  constraint.torque_q32: -0.986629
  constraint.torque_q41: -0.981435
  constraint.torque_q42: -0.973549
  constraint.normal_force: 4.89251e-06
  constraint.friction+: -0.0774603
  constraint.friction-: -0.116464
  constraint.torso: -0.840277
  constraint.clearance: -1.39182e-07
  constraint.corner_previous_front: -0.0740003
  constraint.corner_current_front: -3.67122
  constraint.clearance_mid: -3.55149
  constraint.swing_descent: -5.94236
  constraint.impact_friction+: -0.679052
  constraint.impact_friction-: -0.303124
  constraint.liftoff: -0.32341
  constraint.speed_min: -1.35677
