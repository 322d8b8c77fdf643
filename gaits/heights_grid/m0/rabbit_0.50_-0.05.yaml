format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.21793821950425907
  theta_minus: 0.4234415943656763
bezier:
  degree: 5
  coefficients:
    q31: [-0.25754706987984127, -0.032418060198833754, 0.082105177117048775, 0.19149930655703229, 0.31529641342964265, 0.40783081260292353]
    q32: [0.40783081260292353, 0.38091802549590364, -0.10362461203963234, -0.69509014264122715, -0.5814633609463391, -0.25754706987984127]
    q41: [0.19426597686403493, 0.013467484617969538, 0, 9.8067621748530774e-18, 1.1305310365822724e-16, 0.14626983963837606]
    q42: [0.14626983963837606, 0.41255410064396647, 1.7666998170699988, 1.8, 1.1336236437653322, 0.19426597686403493]
properties:
  dtheta_plus: 1.2035218489413859
  step_length: 0.5
  step_height: -0.050000000000000003
  step_duration: 0.67356498036706824
  speed: 0.74231887727820756
  max_abs_torque: 14.70912776083691
  min_normal_force_mg: 0.50429554751827832
  max_friction_ratio: 0.50001497015345808
  swing_clearance_mid: 0.21721757974304345
  cost_of_transport: 0.11670417155157486
  torque_cost: 69.037797399153234
  zero_dynamics_eigenvalue: 0.5118061413554037
  impact_friction_ratio: 0.40782659085034068
  liftoff_velocity: 0.64491541841211641
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 69.0378
  max_constraint_violation: 7.52819e-06
  feasible: true
  evaluations: 612
  seconds: 0.149015
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.05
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
  constraint.periodicity: 7.04496e-07
  constraint.eigenvalue: -0.388194
  constraint.phase_velocity: -11.1137
  constraint.torque_q31: -0.997892
  constraint.torque_q32: -0.997239
  constraint.torque_q41: -0.999248
  constraint.torque_q42: -0.990384
  constraint.normal_force: -0.304296
  constraint.friction+: 7.52819e-06
  constraint.friction-: -0.262126
  constraint.torso: -0.902459
  constraint.clearance: 9.58911e-07
  constraint.corner_previous_front: -0.662501
  constraint.corner_current_front: -3.01916
  constraint.clearance_mid: -3.34435
  constraint.swing_descent: -2.89767
  constraint.impact_friction+: -0.840608
  constraint.impact_friction-: -0.0853486
  constraint.liftoff: -0.351966
  constraint.speed_min: -1.47439
