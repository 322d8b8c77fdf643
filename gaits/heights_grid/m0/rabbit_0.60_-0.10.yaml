format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22400709973411786
  theta_minus: 0.55846824955003649
bezier:
  degree: 5
  coefficients:
    q31: [-0.27791383168862938, -0.076077111079136728, 0.12358234313832024, 0.24222404981020143, 0.4018346021666388, 0.52674658637707927]
    q32: [0.52674658637707927, 0.44533840561198917, -0.019253221415804891, -0.65591442920944554, -0.61388851360806529, -0.27791383168862938]
    q41: [0.17671140567284219, 0.036775308764613907, 2.78689245058393e-16, 2.5169017574378058e-16, 0, 0.13234126810973362]
    q42: [0.13234126810973362, 0.47160613305259258, 1.8, 1.7999999999999998, 1.2261212874636183, 0.17671140567284219]
properties:
  dtheta_plus: 1.2798263143598567
  step_length: 0.60000000000000009
  step_height: -0.10000000000000001
  step_duration: 0.66853273014974379
  speed: 0.89748784605595433
  max_abs_torque: 18.912432092040781
  min_normal_force_mg: 0.33146378474936461
  max_friction_ratio: 0.50002579918217338
  swing_clearance_mid: 0.23970325196221109
  cost_of_transport: 0.135168918838181
  torque_cost: 92.497531926583363
  zero_dynamics_eigenvalue: 0.40025231461200461
  impact_friction_ratio: 0.3928166221761864
  liftoff_velocity: 0.71854016352608197
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 92.4976
  max_constraint_violation: 8.60325e-06
  feasible: true
  evaluations: 563
  seconds: 0.092315
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: 8.75052e-07
  constraint.eigenvalue: -0.499748
  constraint.phase_velocity: -17.4358
  constraint.torque_q31: -0.995305
  constraint.torque_q32: -0.994912
  constraint.torque_q41: -0.999001
  constraint.torque_q42: -0.984103
  constraint.normal_force: -0.131464
  constraint.friction+: 8.60325e-06
  constraint.friction-: -0.289019
  constraint.torso: -0.942585
  constraint.reach: -0.4
  constraint.clearance: 9.50057e-07
  constraint.corner_previous_front: -0.393953
  constraint.corner_current_front: -3.32884
  constraint.clearance_mid: -3.79407
  constraint.swing_descent: -3.20121
  constraint.impact_friction+: -0.831002
  constraint.impact_friction-: -0.0997625
  constraint.liftoff: -0.312897
  constraint.speed_min: -1.99162
