format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12893117591300013
  theta_minus: 0.40576357217800813
bezier:
  degree: 5
  coefficients:
    q31: [-0.10855837373198929, 0.08659478812484428, 0.0068249223948494021, 0.19698200976160102, 0.16098149923824304, 0.1398008747578611]
    q32: [0.1398008747578611, -0.0058509618694956578, -0.60011425725465739, -0.68858901003213013, -0.38494352662630105, -0.10855837373198929]
    q41: [0.11469655604950434, -0.073503522184359335, 0, 4.7916875510579934e-17, 0.37955795020784527, 0.68736755525182003]
    q42: [0.68736755525182003, 1.129014227599386, 1.8, 1.8, 0.94441518917981804, 0.11469655604950434]
properties:
  dtheta_plus: 0.84985840468773732
  step_length: 0.39999999999999991
  step_height: -0.10000000000000001
  step_duration: 0.60913357155216419
  speed: 0.65667042284459809
  max_abs_torque: 13.355970368662184
  min_normal_force_mg: 0.19136549828924962
  max_friction_ratio: 0.28912689385396817
  swing_clearance_mid: 0.22135426579160436
  cost_of_transport: 0.18716019061331832
  torque_cost: 106.66297444663303
  zero_dynamics_eigenvalue: 0.36143658710792914
  impact_friction_ratio: 0.20204135885960031
  liftoff_velocity: 0.74745001278514656
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 106.662
  max_constraint_violation: 7.37074e-06
  feasible: true
  evaluations: 714
  seconds: 0.146545
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.1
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
  constraint.periodicity: -7.37074e-06
  constraint.eigenvalue: -0.538563
  constraint.phase_velocity: -8.2648
  constraint.torque_q31: -0.998754
  constraint.torque_q32: -0.994503
  constraint.torque_q41: -0.992072
  constraint.torque_q42: -0.993726
  constraint.normal_force: 3.88815e-06
  constraint.friction+: -0.0568149
  constraint.friction-: -0.139945
  constraint.torso: -0.870465
  constraint.reach: -0.4
  constraint.clearance: -1.11895e-07
  constraint.corner_previous_front: -0.212981
  constraint.corner_current_front: -3.25656
  constraint.clearance_mid: -3.42709
  constraint.swing_descent: -5.72438
  constraint.impact_friction+: -0.688137
  constraint.impact_friction-: -0.292057
  constraint.liftoff: -0.406651
  constraint.speed_min: -1.18892
