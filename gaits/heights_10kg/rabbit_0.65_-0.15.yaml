format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20539081996749689
  theta_minus: 0.65725216007434062
bezier:
  degree: 5
  coefficients:
    q31: [-0.23231357412000511, -0.0095761202721271754, 0.13681759650065448, 0.21334878056777287, 0.45580992398315784, 0.61952454976569482]
    q32: [0.61952454976569482, 0.47722496933905767, -0.072111268590332969, -0.78280132754153697, -0.64318954070635526, -0.23231357412000511]
    q41: [0.13684143931526765, -0.023275402737733764, 1.7447144942874676e-16, 5.1474046620856022e-17, 0.012182883423898987, 0.15845115162754281]
    q42: [0.15845115162754281, 0.61888526070939265, 1.8, 1.8, 1.3180039991800907, 0.13684143931526765]
properties:
  dtheta_plus: 1.2738777875861822
  step_length: 0.64999999999999991
  step_height: -0.14999999999999999
  step_duration: 0.65563009068320843
  speed: 0.99141270243203505
  max_abs_torque: 31.470795154453466
  min_normal_force_mg: 0.19999962400450449
  max_friction_ratio: 0.50004928540427829
  swing_clearance_mid: 0.24225541263467712
  cost_of_transport: 0.17043994578268029
  torque_cost: 108.47338699803244
  zero_dynamics_eigenvalue: 0.32549586750234227
  impact_friction_ratio: 0.31365174379988775
  liftoff_velocity: 0.747872459821188
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:28:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 108.473
  max_constraint_violation: 9.91465e-06
  feasible: true
  evaluations: 476
  seconds: 0.194099
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.15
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
  constraint.periodicity: 7.31726e-07
  constraint.eigenvalue: -0.574504
  constraint.phase_velocity: -21.2796
  constraint.torque_q31: -0.993375
  constraint.torque_q32: -0.994995
  constraint.torque_q41: -0.99946
  constraint.torque_q42: -0.955982
  constraint.normal_force: 1.69007e-07
  constraint.friction+: 9.91465e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.930837
  constraint.clearance: 8.37054e-07
  constraint.corner_previous_front: -0.177099
  constraint.corner_current_front: -3.65257
  constraint.clearance_mid: -3.84511
  constraint.swing_descent: -3.61522
  constraint.impact_friction+: -0.776359
  constraint.impact_friction-: -0.177807
  constraint.liftoff: -0.277149
