format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1689540386093405
  theta_minus: 0.48933940968471556
bezier:
  degree: 5
  coefficients:
    q31: [-0.17872134790142849, 0.051271467581648245, 0.10625016793032063, 0.15150844545259412, 0.25947122553710072, 0.31217525355381803]
    q32: [0.31217525355381803, 0.20075674942929056, -0.2725271583056999, -0.82019178125652081, -0.51370607326977324, -0.17872134790142849]
    q41: [0.13339358099455537, -0.05182023855934545, 1.5069774922838071e-18, 0, 0.21202603017234953, 0.46818727467217441]
    q42: [0.46818727467217441, 0.89622790941837871, 1.8, 1.8, 1.071942526394924, 0.13339358099455537]
properties:
  dtheta_plus: 1.1024786482089262
  step_length: 0.49999999999999983
  step_height: -0.10000000000000001
  step_duration: 0.61583070860130085
  speed: 0.8119114441948172
  max_abs_torque: 20.627000254235455
  min_normal_force_mg: 0.19235711260408556
  max_friction_ratio: 0.46245739862945451
  swing_clearance_mid: 0.22627474792882762
  cost_of_transport: 0.15432515549929873
  torque_cost: 82.250075975552619
  zero_dynamics_eigenvalue: 0.37124173912346342
  impact_friction_ratio: 0.26848305595495392
  liftoff_velocity: 0.77899507129417933
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 82.2499
  max_constraint_violation: 6.06258e-06
  feasible: true
  evaluations: 494
  seconds: 0.0778212
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.1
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
  constraint.periodicity: -4.1258e-06
  constraint.eigenvalue: -0.528758
  constraint.phase_velocity: -13.9883
  constraint.torque_q31: -0.997945
  constraint.torque_q32: -0.991972
  constraint.torque_q41: -0.998962
  constraint.torque_q42: -0.98109
  constraint.normal_force: 6.06258e-06
  constraint.friction+: -0.00750839
  constraint.friction-: -0.172046
  constraint.clearance: 9.08397e-08
  constraint.corner_previous_front: -0.250466
  constraint.corner_current_front: -3.37465
  constraint.clearance_mid: -3.52549
  constraint.swing_descent: -4.25468
  constraint.impact_friction+: -0.742198
  constraint.impact_friction-: -0.223598
  constraint.liftoff: -0.356783
