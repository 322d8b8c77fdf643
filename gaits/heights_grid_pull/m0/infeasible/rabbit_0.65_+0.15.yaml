format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50730320767895531
  theta_minus: 0.42516931707533073
bezier:
  degree: 5
  coefficients:
    q31: [-1.4024814414973192, -2.5299032599375657, -0.33963925921519433, 0.31839431899974469, 0.61673085462217081, 0.062432779946157091]
    q32: [0.062432779946157091, -0.86333054424457956, 1.5, -1.4999999999968958, -1.5, -1.4024814414973192]
    q41: [1.2000012, 1.7607866854354106, 0, 1.7999681630374453, 0, 0.13511780662161921]
    q42: [0.13511780662161921, 0.36214773722047588, 1.7999999999994489, 1.8, 1.7999999999935443, 1.2000012]
properties:
  dtheta_plus: 0.64832210202214779
  step_length: 0.65000000000000002
  step_height: 0.14999999999999999
  step_duration: 536172.49759915587
  speed: 1.212296421227375e-06
  max_abs_torque: 142.18182044020699
  min_normal_force_mg: 0.53720320392011067
  max_friction_ratio: 1.1049287901906344
  swing_clearance_mid: 0.15176872884462214
  cost_of_transport: 1.1668633517852478
  torque_cost: 8264796705.2843018
  zero_dynamics_eigenvalue: 0.31844431003284701
  impact_friction_ratio: 0.11334686013513855
  liftoff_velocity: 0.095777039992963109
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 17093.1
  max_constraint_violation: 0.734475
  feasible: false
  evaluations: 924
  seconds: 0.271283
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.15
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
  constraint.periodicity: -0.157191
  constraint.eigenvalue: -0.581556
  constraint.phase_velocity: 0.611392
  constraint.torque_q31: 0.703202
  constraint.torque_q32: -0.335039
  constraint.torque_q41: -0.455638
  constraint.torque_q42: -0.976201
  constraint.normal_force: -0.254005
  constraint.friction+: 0.353565
  constraint.friction-: 0.520348
  constraint.torso: 0.0818411
  constraint.contact_pull: 0.734475
  constraint.reach: 2.33473e-07
  constraint.clearance: 0.00715526
  constraint.corner_current_back: -2.86552
  constraint.corner_target_near: -3.69012
  constraint.clearance_mid: -2.03537
  constraint.swing_descent: -16.9187
  constraint.touchdown_forward: -3.84699
  constraint.impact_friction+: -0.384193
  constraint.impact_friction-: -0.609444
  constraint.liftoff: -0.101482
  constraint.speed_min: -0.306405
