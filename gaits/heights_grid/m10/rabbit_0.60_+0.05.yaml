format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46785074593398718
  theta_minus: 0.30964402061148744
bezier:
  degree: 5
  coefficients:
    q31: [-1.1827259180684293, -1.2106551054499208, -0.64345681763776097, -0.19534476471665554, -0.90328687273054187, -0.37765333444592342]
    q32: [-0.37765333444592342, 0.092676520899865389, -0.21561495224478075, -1.199307874785575, -1.5, -1.1827259180684293]
    q41: [0.26630864846074653, 0.68891127327135249, 2.4161286595161856e-16, 3.3000297745909134e-16, 0.68607235520625132, 0.2111530143066839]
    q42: [0.2111530143066839, -0.40882565215920796, 1.8, 1.1861525371468851, 0.35271992587618611, 0.26630864846074653]
properties:
  dtheta_plus: 1.4427917264487582
  step_length: 0.59999999999999987
  step_height: 0.050000000000000003
  step_duration: 1.0238003674720999
  speed: 0.58605175292276968
  max_abs_torque: 126.49790950858394
  min_normal_force_mg: 1.1178483951877378
  max_friction_ratio: 0.47635244406144361
  swing_clearance_mid: 0.093955392601894727
  cost_of_transport: 0.32808085639068019
  torque_cost: 2406.793937533374
  zero_dynamics_eigenvalue: 0.72711629594012916
  impact_friction_ratio: 0.36822817236919442
  liftoff_velocity: 0.39707217356852653
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2406.78
  max_constraint_violation: 3.89441e-06
  feasible: true
  evaluations: 1090
  seconds: 0.176104
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -3.89441e-06
  constraint.eigenvalue: -0.172884
  constraint.phase_velocity: -3.75312
  constraint.torque_q31: -0.288801
  constraint.torque_q32: -0.836258
  constraint.torque_q41: -0.962633
  constraint.torque_q42: -0.926627
  constraint.normal_force: -0.917845
  constraint.friction+: -0.0717094
  constraint.friction-: -0.0270608
  constraint.torso: -9.54213e-07
  constraint.reach: -0.4
  constraint.clearance: -5.03575e-07
  constraint.corner_current_back: -1.16375
  constraint.corner_target_near: -7.16449e-06
  constraint.clearance_mid: -0.879108
  constraint.swing_descent: -3.71286
  constraint.impact_friction+: -0.814747
  constraint.impact_friction-: -0.123655
  constraint.liftoff: -0.198843
  constraint.speed_min: -0.953572
