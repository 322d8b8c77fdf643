format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17047391839621695
  theta_minus: 0.20944224277217394
bezier:
  degree: 5
  coefficients:
    q31: [-0.31758740999025847, -0.10158924860245547, -0.018543982133817943, 0.08547457702419882, 0.10396750677428852, 0.12696669628267646]
    q32: [0.12696669628267646, 0.096328401677540851, -0.36037887805909335, -0.75213037128757532, -0.64038248897443728, -0.31758740999025847]
    q41: [0.29539272345421996, 0.042365803239053534, 3.7883236528060344e-17, 4.1691735531867451e-20, 3.4883508519737137e-17, 0.16611683324513196]
    q42: [0.16611683324513196, 0.38004119833962036, 1.6915231974949978, 1.8, 1.1179209141461044, 0.29539272345421996]
properties:
  dtheta_plus: 0.81524407122176479
  step_length: 0.29999999999999993
  step_duration: 0.71458219693407365
  speed: 0.41982574053363592
  max_abs_torque: 13.65387215007976
  min_normal_force_mg: 0.63594253281601154
  max_friction_ratio: 0.34342101808507924
  swing_clearance_mid: 0.18842211404671111
  cost_of_transport: 0.13837580744479427
  torque_cost: 89.23327290057199
  zero_dynamics_eigenvalue: 0.68025099094078145
  impact_friction_ratio: 0.3374088863702171
  liftoff_velocity: 0.45315808506176003
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 89.2327
  max_constraint_violation: 4.22566e-06
  feasible: true
  evaluations: 615
  seconds: 0.0980156
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -4.22566e-06
  constraint.eigenvalue: -0.219749
  constraint.phase_velocity: -2.72862
  constraint.torque_q31: -0.994418
  constraint.torque_q32: -0.998312
  constraint.torque_q41: -0.997204
  constraint.torque_q42: -0.991714
  constraint.normal_force: -0.435939
  constraint.friction+: -0.107083
  constraint.friction-: -0.279038
  constraint.torso: -0.986526
  constraint.clearance: -7.25602e-07
  constraint.clearance_mid: -2.76844
  constraint.swing_descent: -5.55262
  constraint.impact_friction+: -0.79346
  constraint.impact_friction-: -0.154058
  constraint.liftoff: -0.435015
  constraint.speed_min: -0.399439
