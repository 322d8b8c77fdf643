format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33327465101584192
  theta_minus: 0.25227762463263881
bezier:
  degree: 5
  coefficients:
    q31: [-0.97102908488693496, -1.0559448479404971, -0.47847492897693772, 0.3673563649498553, -0.17808147448410527, -0.14144228679378126]
    q32: [-0.14144228679378126, -0.33334148184336088, -0.31037309959530174, -0.77990816989025458, -1.5, -0.97102908488693496]
    q41: [0.58615155776791406, 0.61036878660087324, 0, 3.0264021337275161e-16, 0, 0.098082512878567993]
    q42: [0.098082512878567993, 0.29986484235357541, 1.7999999999999996, 1.7999999999999534, 1.7999999999999965, 0.58615155776791406]
properties:
  dtheta_plus: 0.73190507516247372
  step_length: 0.45000000000000007
  step_height: 0.050000000000000003
  step_duration: 1.2360876010575481
  speed: 0.36405186785709825
  max_abs_torque: 51.129324352656027
  min_normal_force_mg: 0.80470985690317254
  max_friction_ratio: 0.40199728510855492
  swing_clearance_mid: 0.22252069204012098
  cost_of_transport: 0.31398817387079048
  torque_cost: 1724.2953385586534
  zero_dynamics_eigenvalue: 0.54305723447435816
  impact_friction_ratio: 0.25220299827592607
  liftoff_velocity: 0.31408779594289365
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1724.29
  max_constraint_violation: 2.56724e-06
  feasible: true
  evaluations: 615
  seconds: 0.19472
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -2.56724e-06
  constraint.eigenvalue: -0.356943
  constraint.phase_velocity: -0.94247
  constraint.torque_q31: -0.884728
  constraint.torque_q32: -0.939323
  constraint.torque_q41: -0.915003
  constraint.torque_q42: -0.977487
  constraint.normal_force: -0.604709
  constraint.friction+: -0.0788632
  constraint.friction-: -0.382632
  constraint.clearance: -2.39544e-09
  constraint.corner_current_back: -4.31889
  constraint.corner_target_near: -0.0450288
  constraint.clearance_mid: -3.45041
  constraint.swing_descent: -11.4768
  constraint.impact_friction+: -0.729364
  constraint.impact_friction-: -0.240273
  constraint.liftoff: -0.282951
