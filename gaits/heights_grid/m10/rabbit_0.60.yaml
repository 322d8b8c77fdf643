format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37646348696733867
  theta_minus: 0.39811352408624023
bezier:
  degree: 5
  coefficients:
    q31: [-0.89404872716453898, -0.89236890024591786, -0.28101296393005765, -0.033265570025769145, -0.39966422053050654, -0.041851155319523603]
    q32: [-0.041851155319523603, 0.14429404805855839, 0.11353726801558338, -0.88144656193253035, -1.3688078230108158, -0.89404872716453898]
    q41: [0.30408023135877726, 0.45589124544736742, 0, 1.5176183436836892e-18, 0.36095740494237583, 0.14883910977590456]
    q42: [0.14883910977590456, -0.13003267234270535, 1.5895327887131014, 1.7456537527314899, 1.3307320414796768, 0.30408023135877726]
properties:
  dtheta_plus: 1.1215186240274442
  step_length: 0.60000000000000009
  step_duration: 1.072004728115062
  speed: 0.55969902395393167
  max_abs_torque: 54.234155329736339
  min_normal_force_mg: 0.64087515528604566
  max_friction_ratio: 0.49997544249268322
  swing_clearance_mid: 0.20715878569224511
  cost_of_transport: 0.22380918187114024
  torque_cost: 950.27662737416904
  zero_dynamics_eigenvalue: 0.51017064477760776
  impact_friction_ratio: 0.46415094753475883
  liftoff_velocity: 0.48651007744697383
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 950.272
  max_constraint_violation: 4.16231e-06
  feasible: true
  evaluations: 5162
  seconds: 0.813141
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -4.16231e-06
  constraint.eigenvalue: -0.389829
  constraint.phase_velocity: -3.47063
  constraint.torque_q31: -0.869273
  constraint.torque_q32: -0.902229
  constraint.torque_q41: -0.992692
  constraint.torque_q42: -0.980552
  constraint.normal_force: -0.440873
  constraint.friction+: -1.55269e-05
  constraint.friction-: -0.314023
  constraint.torso: -0.365842
  constraint.reach: -0.4
  constraint.clearance: -0.100768
  constraint.clearance_mid: -3.14318
  constraint.swing_descent: -2.91018
  constraint.impact_friction+: -0.874539
  constraint.impact_friction-: -0.0325171
  constraint.liftoff: -0.245331
  constraint.speed_min: -0.865697
