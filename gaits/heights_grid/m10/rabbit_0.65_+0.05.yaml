format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50302893703988927
  theta_minus: 0.34418512828026193
bezier:
  degree: 5
  coefficients:
    q31: [-1.1857733311298277, -1.2271155880127314, -0.57679870452341542, -0.38186734604607858, -0.9652421726300725, -0.35653203688535884]
    q32: [-0.35653203688535884, 0.20158790552818973, -0.20911357041791548, -1.4750652578242121, -1.4999999999999989, -1.1857733311298277]
    q41: [0.24640700019079487, 0.78751152035646821, 1.6232962917655039e-16, 0, 0.83075350069079135, 0.28235254234215929]
    q42: [0.28235254234215929, -0.43510113353410534, 1.7999999999999985, 1.2481758521854351, 0.23914253257225859, 0.24640700019079487]
properties:
  dtheta_plus: 1.6474580459013877
  step_length: 0.64999999999999991
  step_height: 0.050000000000000003
  step_duration: 0.95323135930871572
  speed: 0.68189112082021774
  max_abs_torque: 116.43758189667095
  min_normal_force_mg: 0.84927782490536685
  max_friction_ratio: 0.49998940300284145
  swing_clearance_mid: 0.086776939559583655
  cost_of_transport: 0.35192650713826357
  torque_cost: 2419.0544504869608
  zero_dynamics_eigenvalue: 0.78254255677057594
  impact_friction_ratio: 0.41907292059242829
  liftoff_velocity: 0.3972026592096603
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2419.05
  max_constraint_violation: 3.78964e-06
  feasible: true
  evaluations: 714
  seconds: 0.116447
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.05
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
  constraint.periodicity: -3.78964e-06
  constraint.eigenvalue: -0.117457
  constraint.phase_velocity: -5.85734
  constraint.torque_q31: -0.397423
  constraint.torque_q32: -0.91752
  constraint.torque_q41: -0.918254
  constraint.torque_q42: -0.929483
  constraint.normal_force: -0.649273
  constraint.friction+: -0.128126
  constraint.friction-: -6.45351e-06
  constraint.torso: -1.19435e-06
  constraint.reach: -0.4
  constraint.clearance: -5.03532e-07
  constraint.corner_current_back: -1.12163
  constraint.corner_target_near: -7.2315e-06
  constraint.clearance_mid: -0.735539
  constraint.swing_descent: -3.39066
  constraint.impact_friction+: -0.847649
  constraint.impact_friction-: -0.074638
  constraint.liftoff: -0.176099
  constraint.speed_min: -1.27305
