format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.48568935638426614
  theta_minus: 0.40752236609706549
bezier:
  degree: 5
  coefficients:
    q31: [-1.4703062306607089, -2.1803622441549888, -1.2011319011766108, 0.70637516451502802, -0.26555860221516775, -0.18740969521647366]
    q32: [-0.18740969521647366, -0.24167101105121036, 0.32902966937751743, -0.59880719814714656, -1.5, -1.4703062306607089]
    q41: [0.92970182931733059, 1.4334639033184304, 9.4298589831045155e-22, 0, 0.75389903417147175, 0.15033220339152337]
    q42: [0.15033220339152337, -0.63276999016964308, 1.7225973984387251, 1.1959506365879002, 1.8, 0.92970182931733059]
properties:
  dtheta_plus: 0.84245088870158591
  step_length: 0.65000000000000002
  step_height: 0.10000000000000001
  step_duration: 1.3629766590593251
  speed: 0.47689738168268075
  max_abs_torque: 95.670848760894543
  min_normal_force_mg: 0.70624918368215817
  max_friction_ratio: 0.43042221430169203
  swing_clearance_mid: 0.19783151145824412
  cost_of_transport: 0.5177589770448362
  torque_cost: 5938.5898131946824
  zero_dynamics_eigenvalue: 0.43034704456457068
  impact_friction_ratio: 0.35915151874710532
  liftoff_velocity: 0.087450039606919577
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5938.59
  max_constraint_violation: 1.35946e-06
  feasible: true
  evaluations: 1853
  seconds: 0.450892
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.1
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
  constraint.periodicity: -1.35946e-06
  constraint.eigenvalue: -0.469653
  constraint.phase_velocity: -3.17074
  constraint.torque_q31: -0.708463
  constraint.torque_q32: -0.860369
  constraint.torque_q41: -0.593203
  constraint.torque_q42: -0.9666
  constraint.normal_force: -0.506249
  constraint.friction+: -0.166444
  constraint.friction-: -0.127384
  constraint.clearance: 1.07969e-13
  constraint.corner_current_back: -2.84058
  constraint.corner_target_near: 4.11893e-13
  constraint.clearance_mid: -2.95663
  constraint.swing_descent: -8.8961
  constraint.impact_friction+: -0.808583
  constraint.impact_friction-: -0.132558
  constraint.liftoff: -0.0764911
