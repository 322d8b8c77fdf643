format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28000571819006936
  theta_minus: 0.1752751282913779
bezier:
  degree: 5
  coefficients:
    q31: [-0.85445019003067624, -0.88720259437640014, -0.33509035418992572, 0.19851377773006235, -0.18154564882164878, -0.19276605552015261]
    q32: [-0.19276605552015261, -0.44427110899416444, -0.1726269599050208, -1.388181198108918, -1.4999970000014999, -0.85445019003067624]
    q41: [0.60272098381041572, 0.52647993286522354, 6.6500895502114021e-16, 1.8382224318018101e-15, 0, 0.18991440775226304]
    q42: [0.18991440775226304, 0.51851195380089599, 1.8, 1.8, 1.8, 0.60272098381041572]
properties:
  dtheta_plus: 0.5501074882008572
  step_length: 0.34999999999999998
  step_height: 0.050000000000000003
  step_duration: 1.1666693522949811
  speed: 0.2999993094114517
  max_abs_torque: 60.645092739479907
  min_normal_force_mg: 1.0100538925672269
  max_friction_ratio: 0.30468190367888348
  swing_clearance_mid: 0.21705688454108812
  cost_of_transport: 0.493995146697154
  torque_cost: 3122.5937067482678
  zero_dynamics_eigenvalue: 0.60286018432945343
  impact_friction_ratio: 0.084914058925552288
  liftoff_velocity: 0.30552706802981178
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3122.59
  max_constraint_violation: 7.36361e-06
  feasible: true
  evaluations: 1429
  seconds: 0.234648
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 6.87909e-07
  constraint.eigenvalue: -0.29714
  constraint.phase_velocity: -0.440769
  constraint.torque_q31: -0.836874
  constraint.torque_q32: -0.950134
  constraint.torque_q41: -0.854668
  constraint.torque_q42: -0.968958
  constraint.normal_force: -0.810054
  constraint.friction+: -0.197282
  constraint.friction-: -0.534938
  constraint.torso: -0.464303
  constraint.reach: -0.4
  constraint.clearance: 7.08659e-07
  constraint.corner_current_back: -4.18515
  constraint.corner_target_near: -1.05499
  constraint.clearance_mid: -3.34114
  constraint.swing_descent: -17.4282
  constraint.impact_friction+: -0.582817
  constraint.impact_friction-: -0.413598
  constraint.liftoff: -0.347395
  constraint.speed_min: 7.36361e-06
