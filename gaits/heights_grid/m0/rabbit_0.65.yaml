format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38910069645352946
  theta_minus: 0.46167327826778176
bezier:
  degree: 5
  coefficients:
    q31: [-1.1182220263206466, -1.5484283976131477, -0.48846431135721857, 0.46530491710778582, -0.080790535429303562, -0.020360713976956601]
    q32: [-0.020360713976956601, -0.34085244175339213, -0.4300687145473937, -0.21822063524813379, -1.4488396196790354, -1.1182220263206466]
    q41: [0.51044778899929633, 0.93179317525792249, 3.6792993646358671e-20, 0, 0, 0.016273113754538771]
    q42: [0.016273113754538771, 0.19561919112723034, 1.2630853293754913, 1.6873908917274341, 1.7702542586140593, 0.51044778899929633]
properties:
  dtheta_plus: 0.88782757132279821
  step_length: 0.65000000000000002
  step_duration: 1.1494725739256926
  speed: 0.5654767366742055
  max_abs_torque: 48.661218327938442
  min_normal_force_mg: 0.3284915479476414
  max_friction_ratio: 0.49999994909477158
  swing_clearance_mid: 0.18818289551348671
  cost_of_transport: 0.22427687581522493
  torque_cost: 982.59002517030569
  zero_dynamics_eigenvalue: 0.37075610436828316
  impact_friction_ratio: 0.46796636320068347
  liftoff_velocity: 0.35341429647299227
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 982.586
  max_constraint_violation: 3.02804e-06
  feasible: true
  evaluations: 4981
  seconds: 0.77551
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -3.02804e-06
  constraint.eigenvalue: -0.529244
  constraint.phase_velocity: -4.65695
  constraint.torque_q31: -0.895678
  constraint.torque_q32: -0.901411
  constraint.torque_q41: -0.985106
  constraint.torque_q42: -0.989704
  constraint.normal_force: -0.128491
  constraint.friction+: -2.15888e-08
  constraint.friction-: -0.327497
  constraint.torso: 2.45655e-08
  constraint.reach: -0.4
  constraint.clearance: -0.101386
  constraint.clearance_mid: -2.76366
  constraint.swing_descent: -6.07228
  constraint.impact_friction+: -0.876718
  constraint.impact_friction-: -0.0290139
  constraint.liftoff: -0.210911
  constraint.speed_min: -0.884949
