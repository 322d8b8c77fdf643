format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13758866652160717
  theta_minus: 0.54709056361870245
bezier:
  degree: 5
  coefficients:
    q31: [-0.10186048557811681, 0.11494383657600474, -0.0071053489356745509, 0.31101686753704755, 0.25418730836166747, 0.28884116520992364]
    q32: [0.28884116520992364, 0.17639125034237144, -0.59364575288316157, -0.56912735330438236, -0.42098598520270741, -0.10186048557811681]
    q41: [0.11852214214908599, -0.075400789458432066, 0, 0.030252001601690708, 0.44724827335678274, 0.70647730085362437]
    q42: [0.70647730085362437, 1.0911586367457002, 1.8, 1.8, 1.1275586617415367, 0.11852214214908599]
properties:
  dtheta_plus: 0.99667105188563876
  step_length: 0.49999999999999994
  step_height: -0.14999999999999999
  step_duration: 0.62071050440968045
  speed: 0.80552849750064914
  max_abs_torque: 28.549149127701149
  min_normal_force_mg: 0.19347411111972834
  max_friction_ratio: 0.3530218184125043
  swing_clearance_mid: 0.23244219569144309
  cost_of_transport: 0.22261801936331471
  torque_cost: 157.70504396706212
  zero_dynamics_eigenvalue: 0.30522700647619949
  impact_friction_ratio: 0.21651119715105949
  liftoff_velocity: 0.74879667045451792
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 157.704
  max_constraint_violation: 6.61751e-06
  feasible: true
  evaluations: 664
  seconds: 0.150686
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.15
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
  constraint.periodicity: -6.61751e-06
  constraint.eigenvalue: -0.594773
  constraint.phase_velocity: -12.592
  constraint.torque_q31: -0.997192
  constraint.torque_q32: -0.98933
  constraint.torque_q41: -0.975194
  constraint.torque_q42: -0.963775
  constraint.normal_force: 4.56329e-06
  constraint.friction+: -0.063118
  constraint.friction-: -0.126968
  constraint.torso: -0.841685
  constraint.clearance: -4.57274e-08
  constraint.corner_previous_front: -0.0766392
  constraint.corner_current_front: -3.66567
  constraint.clearance_mid: -3.64884
  constraint.swing_descent: -5.16953
  constraint.impact_friction+: -0.700285
  constraint.impact_friction-: -0.277069
  constraint.liftoff: -0.313367
  constraint.speed_min: -1.68511
