format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59230612912801583
  theta_minus: 0.27696053356314021
bezier:
  degree: 5
  coefficients:
    q31: [-1.4746642950314528, -2.5821249747962787, -0.19316451612839969, -0.010945865567121096, 0.42294646643059985, -0.13325530616041831]
    q32: [-0.13325530616041831, -1.0959937084586975, 0.88381711873707081, -1.4999999999995794, -1.5, -1.4746642950314528]
    q41: [1.090676990647419, 1.5844879557950591, 0, 0, 0, 0.1463923382876621]
    q42: [0.1463923382876621, 0.39603728392625581, 1.8, 1.7999999999999607, 1.8, 1.090676990647419]
properties:
  dtheta_plus: 0
  step_length: 0.6000000000000002
  step_height: 0.20000000000000001
  step_duration: 869266.66269115929
  speed: 6.9023698452033412e-07
  max_abs_torque: 43.826277912896046
  min_normal_force_mg: 0.52118617182373772
  max_friction_ratio: 0.50985745299464735
  swing_clearance_mid: 0.21745584319139719
  cost_of_transport: 0.62138426755904808
  torque_cost: 2257861354.1004095
  zero_dynamics_eigenvalue: 0.33821051620494885
  impact_friction_ratio: 0.087616547267252792
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.94007e+08
  max_constraint_violation: 6.5222
  feasible: false
  evaluations: 844
  seconds: 0.220758
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.2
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
  constraint.periodicity: -0.667643
  constraint.eigenvalue: -0.561789
  constraint.phase_velocity: 6.5222
  constraint.torque_q31: -0.116705
  constraint.torque_q32: -0.805028
  constraint.torque_q41: -0.598923
  constraint.torque_q42: -0.978441
  constraint.normal_force: -0.104457
  constraint.friction+: 0.0123521
  constraint.friction-: 0.0308373
  constraint.torso: 0.128006
  constraint.clearance: 0.190792
  constraint.corner_current_back: -4.49108
  constraint.corner_target_near: -1.00005
  constraint.clearance_mid: -3.34912
  constraint.swing_descent: -15.6355
  constraint.impact_friction+: -0.585374
  constraint.impact_friction-: -0.41081
  constraint.liftoff: -0.122691
  constraint.speed_min: 0.999991
