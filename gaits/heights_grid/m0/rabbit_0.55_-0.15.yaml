format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14506934859228354
  theta_minus: 0.59709530854360005
bezier:
  degree: 5
  coefficients:
    q31: [-0.09154569904528162, 0.12416940032665477, 0.23071043476155026, 0.40468149951177351, 0.41356610424056811, 0.46605840409417354]
    q32: [0.46605840409417354, 0.37796676271337548, -0.10627907126305491, -0.50213768610646381, -0.36829305816267188, -0.09154569904528162]
    q41: [0.15082288104127847, -0.0030720479494304176, 2.8419437688039471e-17, 0, 0.29791854674934998, 0.5199439890341353]
    q42: [0.5199439890341353, 0.88078797248044705, 1.8, 1.7999999999999998, 1.1171774852658181, 0.15082288104127847]
properties:
  dtheta_plus: 1.2045284602652795
  step_length: 0.55000000000000004
  step_height: -0.14999999999999999
  step_duration: 0.58144053628958536
  speed: 0.9459264803066183
  max_abs_torque: 24.816390173692927
  min_normal_force_mg: 0.19613822720527785
  max_friction_ratio: 0.47420093674400182
  swing_clearance_mid: 0.24207432830512765
  cost_of_transport: 0.15625504232528034
  torque_cost: 94.100371858781472
  zero_dynamics_eigenvalue: 0.32027283988322824
  impact_friction_ratio: 0.28669924801117241
  liftoff_velocity: 0.78491656176031988
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 94.1002
  max_constraint_violation: 8.54913e-06
  feasible: true
  evaluations: 461
  seconds: 0.0751132
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.15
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
  constraint.periodicity: -8.54913e-06
  constraint.eigenvalue: -0.579727
  constraint.phase_velocity: -21.2364
  constraint.torque_q31: -0.9977
  constraint.torque_q32: -0.997474
  constraint.torque_q41: -0.998273
  constraint.torque_q42: -0.972629
  constraint.normal_force: 6.15408e-06
  constraint.friction+: -0.00614675
  constraint.friction-: -0.148862
  constraint.torso: -0.785108
  constraint.reach: -0.4
  constraint.clearance: -4.49941e-07
  constraint.corner_previous_front: -0.138504
  constraint.corner_current_front: -3.47421
  constraint.clearance_mid: -3.84149
  constraint.swing_descent: -4.83915
  constraint.impact_friction+: -0.756233
  constraint.impact_friction-: -0.20504
  constraint.liftoff: -0.312961
  constraint.speed_min: -2.15311
