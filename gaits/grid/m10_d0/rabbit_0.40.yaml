format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2374460438518963
  theta_minus: 0.27016249742398768
bezier:
  degree: 5
  coefficients:
    q31: [-0.51436645165552131, -0.3270081217891842, -0.17331414762488859, 0.047662716917021584, -0.011202058320658669, 0.10317030689596718]
    q32: [0.10317030689596718, 0.14204197745657279, 0.11679487200026198, -0.78538645731476708, -0.88848933780609618, -0.51436645165552131]
    q41: [0.26388401660596922, 0.090906239077220147, 4.3923556488186105e-17, 9.2897149874686637e-18, 0, 0.044027582054760178]
    q42: [0.044027582054760178, 0.13433652388229592, 0.45139740576991427, 1.8, 1.2128256954618528, 0.26388401660596922]
properties:
  dtheta_plus: 0.95324155683730027
  step_length: 0.39999999999999997
  step_duration: 0.85568407598570395
  speed: 0.46746224596878305
  max_abs_torque: 19.394137819361454
  min_normal_force_mg: 1.0296762510133537
  max_friction_ratio: 0.34541430765796144
  swing_clearance_mid: 0.10297292528147844
  cost_of_transport: 0.14011598053777077
  torque_cost: 174.33636613371402
  zero_dynamics_eigenvalue: 0.67453622901952148
  impact_friction_ratio: 0.36275994728923711
  liftoff_velocity: 0.43780570275713193
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0 m) (step 0.4 m, degree 5, started from the neighbouring load's rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 174.336
  max_constraint_violation: 1.96194e-06
  feasible: true
  evaluations: 578
  seconds: 0.278142
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -1.96194e-06
  constraint.eigenvalue: -0.225464
  constraint.phase_velocity: -2.96006
  constraint.torque_q31: -0.983283
  constraint.torque_q32: -0.98902
  constraint.torque_q41: -0.99472
  constraint.torque_q42: -0.994737
  constraint.normal_force: -0.829676
  constraint.friction+: -0.26214
  constraint.friction-: -0.430184
  constraint.clearance: -0.00110148
  constraint.clearance_mid: -1.05946
  constraint.swing_descent: -3.46775
  constraint.impact_friction+: -0.90505
  constraint.impact_friction-: -0.223019
  constraint.liftoff: -0.358725
