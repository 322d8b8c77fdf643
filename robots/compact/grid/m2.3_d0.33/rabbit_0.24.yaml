format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.17280669947977478
  theta_minus: 0.20254254182029702
bezier:
  degree: 5
  coefficients:
    q31: [-0.31821034189055902, -0.075414582968350075, 0.023255491818515182, 0.014940470509896418, 0.084149667653879101, 0.11943529801306227]
    q32: [0.11943529801306227, 0.061417781073191124, -0.34786442853880223, -0.94200136051391403, -0.76728224872011452, -0.31821034189055902]
    q41: [0.25597362438028964, -0.018564496073713521, 0, 6.4290849796209883e-18, 1.9905684462541849e-15, 0.14186012194781222]
    q42: [0.14186012194781222, 0.39208599937407967, 1.8, 1.8, 1.2976179926998761, 0.25597362438028964]
properties:
  dtheta_plus: 0.90973966028456243
  step_length: 0.24500000000000008
  step_duration: 0.63050571046563664
  speed: 0.38857697231491273
  max_abs_torque: 12.723010718924165
  min_normal_force_mg: 0.62431937350746658
  max_friction_ratio: 0.30958975717815573
  swing_clearance_mid: 0.17098916153113375
  cost_of_transport: 0.1389312119447885
  torque_cost: 57.236187391362833
  zero_dynamics_eigenvalue: 0.70253896971284002
  impact_friction_ratio: 0.21898813940862108
  liftoff_velocity: 0.40570100558632033
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.33 m) (step 0.245 m, degree 5, started from the neighbouring load's rabbit_0.24.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 57.2356
  max_constraint_violation: 4.41874e-06
  feasible: true
  evaluations: 610
  seconds: 0.223589
  nlopt_status: 3
  settings.step_length: 0.245
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.041
  settings.clearance_floor: 0.049
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -4.41874e-06
  constraint.eigenvalue: -0.197461
  constraint.phase_velocity: -3.46078
  constraint.torque_q31: -0.997576
  constraint.torque_q32: -0.998422
  constraint.torque_q41: -0.99906
  constraint.torque_q42: -0.992805
  constraint.normal_force: -0.424314
  constraint.friction+: -0.21502
  constraint.friction-: -0.336954
  constraint.clearance: -4.19178e-07
  constraint.clearance_mid: -3.17047
  constraint.swing_descent: -5.22129
  constraint.impact_friction+: -0.80003
  constraint.impact_friction-: -0.372192
  constraint.liftoff: -0.32402
