format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20401260188988368
  theta_minus: 0.23912941071341243
bezier:
  degree: 5
  coefficients:
    q31: [-0.36476121761503222, -0.125590114264685, -0.021276625491865261, 0.042776331875793584, 0.057943248876348059, 0.16977635201828858]
    q32: [0.16977635201828858, 0.19808590859632669, -0.14687830006317934, -0.81422412330339411, -0.78652162489410282, -0.36476121761503222]
    q41: [0.26397334358618824, 0.0094504464561632195, 9.9639451109219253e-21, 4.2278602966984881e-18, 2.5907438522468882e-16, 0.081182229526138808]
    q42: [0.081182229526138808, 0.21911765683251688, 1.4623609879712391, 1.8, 1.2421811271382344, 0.26397334358618824]
properties:
  dtheta_plus: 0.87798473990231862
  step_length: 0.34999999999999998
  step_duration: 0.85249996741902911
  speed: 0.41055720044146882
  max_abs_torque: 20.516693019243775
  min_normal_force_mg: 0.94789924980414753
  max_friction_ratio: 0.314249796978049
  swing_clearance_mid: 0.17358456030777525
  cost_of_transport: 0.17547492551118843
  torque_cost: 162.94136721222998
  zero_dynamics_eigenvalue: 0.70485404863900725
  impact_friction_ratio: 0.31570623297196015
  liftoff_velocity: 0.43137696823863397
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 162.941
  max_constraint_violation: 2.958e-06
  feasible: true
  evaluations: 581
  seconds: 0.0899889
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -2.958e-06
  constraint.eigenvalue: -0.195146
  constraint.phase_velocity: -1.97331
  constraint.torque_q31: -0.990205
  constraint.torque_q32: -0.993905
  constraint.torque_q41: -0.997625
  constraint.torque_q42: -0.981292
  constraint.normal_force: -0.747895
  constraint.friction+: -0.19785
  constraint.friction-: -0.354497
  constraint.torso: -0.913914
  constraint.reach: -0.4
  constraint.clearance: -3.72017e-07
  constraint.clearance_mid: -2.47169
  constraint.swing_descent: -4.35003
  constraint.impact_friction+: -0.777862
  constraint.impact_friction-: -0.175744
  constraint.liftoff: -0.363147
  constraint.speed_min: -0.368543
