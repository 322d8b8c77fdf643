format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.32044076933356136
  theta_minus: 0.57869257558568787
bezier:
  degree: 5
  coefficients:
    q31: [-0.18391074013634132, -0.7230831468181842, 0.084308929871105415, 0.78953000173909516, 0.38127909202145488, 0.2958328528777785]
    q32: [0.2958328528777785, -0.28496524068864237, -0.48597727210401154, -0.46902768132952055, -0.090748684496964979, -0.18391074013634132]
    q41: [0.017818823523497285, 0.054546870408266127, 0, 0.25016452384582361, 0.75997825557623488, 0.85659832733375607]
    q42: [0.85659832733375607, 0.86076805778095178, 1.7249946774234484, 1.8, 7.1666675981507489e-18, 0.017818823523497285]
properties:
  dtheta_plus: 0.67312351557259431
  step_length: 0.65000000000000013
  step_height: -0.14999999999999999
  step_duration: 1.5773897639927006
  speed: 0.41207316976288433
  max_abs_torque: 72.881143818387571
  min_normal_force_mg: 0.93090862599147928
  max_friction_ratio: 0.47348018949150689
  swing_clearance_mid: 0.14382396998911207
  cost_of_transport: 0.28423384956085834
  torque_cost: 2874.4939717999855
  zero_dynamics_eigenvalue: 0.4934210669900122
  impact_friction_ratio: 0.29899448931447947
  liftoff_velocity: 0.35296547740286477
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2874.49
  max_constraint_violation: 2.54366e-06
  feasible: true
  evaluations: 3985
  seconds: 1.05301
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -1.52699e-06
  constraint.eigenvalue: -0.406579
  constraint.phase_velocity: -0.26753
  constraint.torque_q31: -0.868909
  constraint.torque_q32: -0.993888
  constraint.torque_q41: -0.764021
  constraint.torque_q42: -0.983368
  constraint.normal_force: -0.730972
  constraint.friction+: -0.0278878
  constraint.friction-: -0.351871
  constraint.torso: -0.398117
  constraint.contact_pull: 2.54366e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0392625
  constraint.corner_previous_front: 7.52509e-12
  constraint.corner_current_front: -2.6395
  constraint.clearance_mid: -1.87648
  constraint.swing_descent: -5.58371
  constraint.touchdown_forward: -1.43524e-12
  constraint.impact_friction+: -0.765509
  constraint.impact_friction-: -0.192582
  constraint.liftoff: -0.20478
  constraint.speed_min: -0.373629
