format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36853345636483631
  theta_minus: 0.40640204362937693
bezier:
  degree: 5
  coefficients:
    q31: [-0.96697786514333728, -1.1566669428875898, -0.50187959325542975, 0.23578290920097716, -0.16232763444519702, -0.02531886874812489]
    q32: [-0.02531886874812489, -0.22978073628924506, -0.15941308087032696, 0.21150836501376014, -1.3336528350900634, -0.96697786514333728]
    q41: [0.35117708323419905, 0.54252335471662749, 0, 8.1782051916872843e-05, 1.6940658945086007e-20, 0.017730090432200758]
    q42: [0.017730090432200758, 0.18939307898008767, 1.0202170524375505, 0.15638920878481397, 1.5099383468533591, 0.35117708323419905]
properties:
  dtheta_plus: 0.90483826377738585
  step_length: 0.60000000000000009
  step_duration: 1.1195834549401937
  speed: 0.53591360014519962
  max_abs_torque: 57.754851728531705
  min_normal_force_mg: 0.37701565728525682
  max_friction_ratio: 0.50000321036222251
  swing_clearance_mid: 0.087289831741812041
  cost_of_transport: 0.18580059421380954
  torque_cost: 809.20757777946972
  zero_dynamics_eigenvalue: 0.46352452319909876
  impact_friction_ratio: 0.49999975987700435
  liftoff_velocity: 0.42790670490270932
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 809.205
  max_constraint_violation: 2.5993e-06
  feasible: true
  evaluations: 2397
  seconds: 0.376197
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -2.5993e-06
  constraint.eigenvalue: -0.436475
  constraint.phase_velocity: -4.05401
  constraint.torque_q31: -0.926824
  constraint.torque_q32: -0.851749
  constraint.torque_q41: -0.996895
  constraint.torque_q42: -0.948116
  constraint.normal_force: -0.177014
  constraint.friction+: 1.27481e-06
  constraint.friction-: -0.326314
  constraint.torso: -0.151895
  constraint.reach: -0.4
  constraint.clearance: -2.81567e-07
  constraint.clearance_mid: -0.745797
  constraint.swing_descent: -3.31191
  constraint.impact_friction+: -0.894427
  constraint.impact_friction-: -2.14773e-07
  constraint.liftoff: -0.258479
  constraint.speed_min: -0.786401
