format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4990004993660101
  theta_minus: 0.17022351268255745
bezier:
  degree: 5
  coefficients:
    q31: [-1.0929781387134134, -2.3834500878786509, -0.57776878808558652, -0.16542711362119039, 1.1047352293664732, 0.027711187159145195]
    q32: [0.027711187159145195, -1.3280542205865769, 1.4999999999986642, -1.5, -1.4999999999980167, -1.0929781387134134]
    q41: [1.2000012, 1.4267172852955068, 0, 2.8977341359759379e-13, 0, 0.29707057235201767]
    q42: [0.29707057235201767, 0.63940871208789329, 1.7999999999989149, 1.3626587177976219, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.4499999999999999
  step_height: 0.20000000000000001
  step_duration: 669224.01204856625
  speed: 6.7242058249300084e-07
  max_abs_torque: 158.20696788737212
  min_normal_force_mg: 0.7464824776997816
  max_friction_ratio: 0.86601435663962079
  swing_clearance_mid: 0.22213453575506853
  cost_of_transport: 2.0747893928812511
  torque_cost: 13885364691.359842
  zero_dynamics_eigenvalue: 0.51434425874542178
  impact_friction_ratio: 0.35668939553882117
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 39032.2
  max_constraint_violation: 2.34525
  feasible: false
  evaluations: 880
  seconds: 0.32745
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -0.771475
  constraint.eigenvalue: -0.385656
  constraint.phase_velocity: 0.0327243
  constraint.torque_q31: 2.34525
  constraint.torque_q32: 0.445325
  constraint.torque_q41: -0.370631
  constraint.torque_q42: -0.899766
  constraint.normal_force: -0.465918
  constraint.friction+: 0.536409
  constraint.friction-: 0.226289
  constraint.torso: 0.0007553
  constraint.clearance: 0.139611
  constraint.corner_current_back: -3.83325
  constraint.corner_target_near: -3.39677
  constraint.clearance_mid: -3.44269
  constraint.swing_descent: -38.1305
  constraint.impact_friction+: -0.134981
  constraint.impact_friction-: -0.806896
  constraint.liftoff: -0.213608
