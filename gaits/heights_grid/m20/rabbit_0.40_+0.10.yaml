format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.32328909968487063
  theta_minus: 0.22051262202472122
bezier:
  degree: 5
  coefficients:
    q31: [-1.1203826415079843, -1.6691111708339623, -0.76681452035309394, 0.13164539134420433, 0.14467795356262395, -0.2212107446222793]
    q32: [-0.2212107446222793, -0.84763563762180516, 1.5, -1.3213991417418127, -1.4999970000014999, -1.1203826415079843]
    q41: [0.94629436730153249, 1.1261523249123673, 2.6025087304388378e-19, 3.8664142366402624e-16, 3.4795584077614624e-18, 0.23555401694930625]
    q42: [0.23555401694930625, 0.56379653877856928, 1.8, 0.94140205875104543, 1.8, 0.94629436730153249]
properties:
  dtheta_plus: 0.41482853051475355
  step_length: 0.39999999999999997
  step_height: 0.10000000000000001
  step_duration: 1.333332578211095
  speed: 0.30000016990259981
  max_abs_torque: 116.19083661938191
  min_normal_force_mg: 1.2452006346181934
  max_friction_ratio: 0.32073959656663714
  swing_clearance_mid: 0.26123780595870472
  cost_of_transport: 0.80064776391505377
  torque_cost: 10514.306204513268
  zero_dynamics_eigenvalue: 0.5459118060784951
  impact_friction_ratio: 0.16278922773210699
  liftoff_velocity: 0.10246432039742184
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 10514.3
  max_constraint_violation: 4.11307e-06
  feasible: true
  evaluations: 4243
  seconds: 0.743312
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.1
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
  constraint.periodicity: 3.2153e-07
  constraint.eigenvalue: -0.354088
  constraint.phase_velocity: -1.32405
  constraint.torque_q31: -0.791704
  constraint.torque_q32: -0.800511
  constraint.torque_q41: -0.399987
  constraint.torque_q42: -0.971871
  constraint.normal_force: -1.0452
  constraint.friction+: -0.448501
  constraint.friction-: -0.357306
  constraint.torso: -2.85761e-07
  constraint.reach: -1.07289e-05
  constraint.clearance: 3.29446e-07
  constraint.corner_current_back: -3.07789
  constraint.corner_target_near: -1.98369
  constraint.clearance_mid: -4.22476
  constraint.swing_descent: -21.738
  constraint.impact_friction+: -0.33283
  constraint.impact_friction-: -0.654178
  constraint.liftoff: -0.183296
  constraint.speed_min: 4.11307e-06
