format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36226131723582733
  theta_minus: 0.41502468783056529
bezier:
  degree: 5
  coefficients:
    q31: [-1.0791924856527684, -1.2439522829003982, -0.64543070367710886, 0.21122058922421982, -0.2181685521614852, -0.10287373324765647]
    q32: [-0.10287373324765647, -0.29447083672120783, -0.39829549458769731, -0.4596314303021764, -1.4501264246941918, -1.0791924856527684]
    q41: [0.41462669347644077, 0.5741457997382301, 0, 0, 4.9202026323634171e-19, 0.016561198799002311]
    q42: [0.016561198799002311, 0.17694152577569272, 1.3118568172745919, 1.7501633831960588, 1.6128699889434186, 0.41462669347644077]
properties:
  dtheta_plus: 0.96226966347690057
  step_length: 0.60000000000000009
  step_duration: 1.0586129244076592
  speed: 0.56677940176833441
  max_abs_torque: 49.342110880122675
  min_normal_force_mg: 0.39576927492731334
  max_friction_ratio: 0.5999999724169317
  swing_clearance_mid: 0.20713763277872341
  cost_of_transport: 0.19470513779689608
  torque_cost: 626.60347816138824
  zero_dynamics_eigenvalue: 0.42474305470816437
  impact_friction_ratio: 0.48279976407823993
  liftoff_velocity: 0.45162677673359564
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --out gaits/library (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: c1e80fb-dirty
  date: 2026-12-13T13:41:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 626.602
  max_constraint_violation: 2.46112e-06
  feasible: true
  evaluations: 2652
  seconds: 0.714575
  nlopt_status: 3
  settings.step_length: 0.6
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -2.46112e-06
  constraint.eigenvalue: -0.475257
  constraint.phase_velocity: -4.92816
  constraint.torque_q31: -0.945368
  constraint.torque_q32: -0.891793
  constraint.torque_q41: -0.992211
  constraint.torque_q42: -0.987196
  constraint.normal_force: -0.195769
  constraint.friction+: 1.53067e-07
  constraint.friction-: -0.389455
  constraint.clearance: -0.14091
  constraint.clearance_mid: -3.14275
  constraint.swing_descent: -4.6596
  constraint.impact_friction+: -0.975101
  constraint.impact_friction-: -0.105543
  constraint.liftoff: -0.26685
