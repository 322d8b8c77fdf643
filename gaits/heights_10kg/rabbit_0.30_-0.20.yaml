format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.027454222218251466
  theta_minus: 0.43469663715780132
bezier:
  degree: 5
  coefficients:
    q31: [0.18715424723635177, 0.3517224188136624, 0.39738310092404094, 0.3938261923406331, 0.26596489125208395, 0.09504594971387037]
    q32: [0.09504594971387037, -0.045254409201697293, -0.00063767197520927621, -0.092261925688615146, 0.091502128834401814, 0.18715424723635177]
    q41: [0.091481686202931359, -0.19689947795804241, 0.024614683588151214, 0.44468608149859801, 0.84766789812414423, 1.2]
    q42: [1.2, 1.5014841222284592, 1.6876692339248132, 1.8, 0.94251064299886156, 0.091481686202931359]
properties:
  dtheta_plus: 0.624436732698472
  step_length: 0.30000000000000004
  step_height: -0.20000000000000001
  step_duration: 0.48650936861800659
  speed: 0.61663766281045984
  max_abs_torque: 22.293778802542633
  min_normal_force_mg: 0.19980514662463919
  max_friction_ratio: 0.46679787471833406
  swing_clearance_mid: 0.25117491251340945
  cost_of_transport: 0.52102929544036225
  torque_cost: 559.07628775167041
  zero_dynamics_eigenvalue: 0.3147105213406442
  impact_friction_ratio: 0.11709805048007577
  liftoff_velocity: 0.62151919261798649
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.3 m, height -0.2 m, degree 5, started from rabbit_0.30_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 559.075
  max_constraint_violation: 6.24271e-06
  feasible: true
  evaluations: 4204
  seconds: 1.21995
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.2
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
  constraint.periodicity: -2.33536e-06
  constraint.eigenvalue: -0.585289
  constraint.phase_velocity: -8.74806
  constraint.torque_q31: -0.978459
  constraint.torque_q32: -0.981205
  constraint.torque_q41: -0.979681
  constraint.torque_q42: -0.984204
  constraint.normal_force: 6.24271e-06
  constraint.friction+: -0.109832
  constraint.friction-: -0.00663968
  constraint.clearance: -1.05716e-06
  constraint.corner_previous_front: -0.327157
  constraint.corner_current_front: -1.37088
  constraint.clearance_mid: -4.0235
  constraint.swing_descent: -10.6967
  constraint.impact_friction+: -0.61291
  constraint.impact_friction-: -0.380303
  constraint.liftoff: -0.355771
