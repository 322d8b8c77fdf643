format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58854132219762945
  theta_minus: -0.061567187124138611
bezier:
  degree: 5
  coefficients:
    q31: [-1.3943855058210666, -2.733937900174765, -0.54828240230974878, -0.45951378784131119, 0.55556965596383168, -0.44479103462279712]
    q32: [-0.44479103462279712, -1.9195447226592326, 1.3404011829775075, -1.4784182051655645, -1.4995295605975894, -1.3943855058210666]
    q41: [0.9072863593445839, 0.81766387482056546, 1.3722380120484685e-06, 0.25005584707155537, 0, 0.062045687095026669]
    q42: [0.062045687095026669, 0.18146294174265135, 1.6539999372659349, 1.8, 1.8, 0.9072863593445839]
properties:
  dtheta_plus: 0.38179177849742379
  step_length: 0.34999999999999981
  step_height: 0.20000000000000001
  step_duration: 56211.081648920888
  speed: 6.2265302451570763e-06
  max_abs_torque: 1129915956.3421361
  min_normal_force_mg: -3550665.2527528382
  max_friction_ratio: 75.699705422405472
  swing_clearance_mid: 0.18158954248570675
  cost_of_transport: 1747167.2590495313
  torque_cost: 1435873159192543
  zero_dynamics_eigenvalue: 99422.791496554346
  impact_friction_ratio: 0.064037502634846963
  liftoff_velocity: 0.19178840702088065
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.94255e+19
  max_constraint_violation: 3.4328e+12
  feasible: false
  evaluations: 272
  seconds: 0.0365983
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
  settings.step_height: 0.2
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
  constraint.periodicity: -148039
  constraint.eigenvalue: 99421.9
  constraint.phase_velocity: 1.49917e+11
  constraint.torque_q31: 3.4328e+12
  constraint.torque_q32: 1.26263e+12
  constraint.torque_q41: 7.22466e+11
  constraint.torque_q42: 3.62865e+10
  constraint.normal_force: 1.48512e+06
  constraint.friction+: 517185
  constraint.friction-: 1.34023e+06
  constraint.clearance: 0.377692
  constraint.corner_current_back: -4.38609
  constraint.corner_target_near: -2.79185
  constraint.clearance_mid: -2.63179
  constraint.swing_descent: -38.7139
  constraint.impact_friction+: -0.435071
  constraint.impact_friction-: -0.562885
  constraint.liftoff: -0.398138
