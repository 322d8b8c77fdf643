format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.21083190396936524
  theta_minus: 0.32992281676824148
bezier:
  degree: 5
  coefficients:
    q31: [-0.22146776899708354, -0.035318914533959439, -0.24490848201220466, 0.41735979789555128, -0.12852921708548168, -0.064327680511708063]
    q32: [-0.064327680511708063, -0.039266113995444073, -0.90667695542406634, -0.56414473785368813, -0.56328343458979668, -0.22146776899708354]
    q41: [0.13958528356170963, -0.060699681430855801, 3.0202018525536146e-20, 0.12604154147420996, 0.75449791891829909, 0.90681454806617223]
    q42: [0.90681454806617223, 0.99448102696984808, 1.62048173064955, 1.0601504720305055, 0.58569866427133921, 0.13958528356170963]
properties:
  dtheta_plus: 0.74241283785049772
  step_length: 0.40000000000000002
  step_height: -0.10000000000000001
  step_duration: 1.2965522064332147
  speed: 0.30851052353718239
  max_abs_torque: 65.766406119665064
  min_normal_force_mg: 1.0662287687859102
  max_friction_ratio: 0.49106581949105921
  swing_clearance_mid: 0.11794858360838961
  cost_of_transport: 0.40523627972486592
  torque_cost: 2739.1299445071709
  zero_dynamics_eigenvalue: 0.48555979639934832
  impact_friction_ratio: 0.14411329010741225
  liftoff_velocity: 0.40685469034214833
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2739.12
  max_constraint_violation: 3.83559e-06
  feasible: true
  evaluations: 2737
  seconds: 0.505877
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.1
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
  constraint.periodicity: -2.69844e-06
  constraint.eigenvalue: -0.41444
  constraint.phase_velocity: -9.62672e-05
  constraint.torque_q31: -0.877323
  constraint.torque_q32: -0.968677
  constraint.torque_q41: -0.808121
  constraint.torque_q42: -0.998621
  constraint.normal_force: -0.866338
  constraint.friction+: -0.0106145
  constraint.friction-: -0.482116
  constraint.torso: -0.831106
  constraint.contact_pull: 3.83559e-06
  constraint.reach: -0.4
  constraint.clearance: -2.46403e-09
  constraint.corner_previous_front: -7.69771e-09
  constraint.corner_current_front: -2.1473
  constraint.clearance_mid: -1.35897
  constraint.swing_descent: -6.12613
  constraint.touchdown_forward: 1.85707e-08
  constraint.impact_friction+: -0.637527
  constraint.impact_friction-: -0.352248
  constraint.liftoff: -0.275945
  constraint.speed_min: -0.0283885
