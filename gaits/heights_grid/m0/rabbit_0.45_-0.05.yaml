format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18592062759334277
  theta_minus: 0.39162884967289935
bezier:
  degree: 5
  coefficients:
    q31: [-0.18649284130507493, 0.034442625246918407, 0.13806352480920389, 0.18017373356030916, 0.33028968298689271, 0.34936515591881134]
    q32: [0.34936515591881134, 0.25723693817521365, -0.1736899314540849, -0.72114010428066211, -0.47760294818521287, -0.18649284130507493]
    q41: [0.17978002930822465, -0.017173674233832065, 3.7728806234397063e-17, 0, 0.014441779144314429, 0.26316298939293631]
    q42: [0.26316298939293631, 0.64360550285344365, 1.8, 1.8, 1.0450696620866797, 0.17978002930822465]
properties:
  dtheta_plus: 1.1083104184173174
  step_length: 0.44999999999999996
  step_height: -0.050000000000000003
  step_duration: 0.62224002174211079
  speed: 0.72319359776974257
  max_abs_torque: 10.518139212014823
  min_normal_force_mg: 0.3206556686739781
  max_friction_ratio: 0.50002394870998357
  swing_clearance_mid: 0.21696041049709758
  cost_of_transport: 0.11027764903226965
  torque_cost: 57.519726776866804
  zero_dynamics_eigenvalue: 0.49833024862319197
  impact_friction_ratio: 0.36302506864731204
  liftoff_velocity: 0.67172402405321574
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 57.5197
  max_constraint_violation: 7.64794e-06
  feasible: true
  evaluations: 664
  seconds: 0.161268
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: 5.82963e-07
  constraint.eigenvalue: -0.40167
  constraint.phase_velocity: -11.0079
  constraint.torque_q31: -0.997341
  constraint.torque_q32: -0.997956
  constraint.torque_q41: -0.999329
  constraint.torque_q42: -0.995083
  constraint.normal_force: -0.120656
  constraint.friction+: 7.64794e-06
  constraint.friction-: -0.305165
  constraint.torso: -0.847972
  constraint.clearance: 8.09262e-07
  constraint.corner_previous_front: -0.559881
  constraint.corner_current_front: -3.00797
  constraint.clearance_mid: -3.33921
  constraint.swing_descent: -3.55439
  constraint.impact_friction+: -0.811224
  constraint.impact_friction-: -0.128753
  constraint.liftoff: -0.391478
  constraint.speed_min: -1.41064
