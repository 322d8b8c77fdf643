format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.17388764141590957
  theta_minus: 0.20138576108219133
bezier:
  degree: 5
  coefficients:
    q31: [-0.31970838474119029, -0.063341773597651085, 0.027238445122914848, 0.019314716486398154, 0.082020474225925233, 0.11418573169829167]
    q32: [0.11418573169829167, 0.065754370642538501, -0.32499000357453656, -0.9392955502606285, -0.81189270045404316, -0.31970838474119029]
    q41: [0.24915268293959519, -0.049360193412330111, 3.0878514957903229e-16, 0.0038172611387350111, 5.0390104062725543e-16, 0.14176888837251461]
    q42: [0.14176888837251461, 0.37464499174791971, 1.8, 1.7999999999999998, 1.410844198359601, 0.24915268293959519]
properties:
  dtheta_plus: 0.90039406472601502
  step_length: 0.245
  step_duration: 0.63989246501105435
  speed: 0.38287683227488473
  max_abs_torque: 14.498768279911161
  min_normal_force_mg: 0.64483842846527317
  max_friction_ratio: 0.28716062185211333
  swing_clearance_mid: 0.17493829995829671
  cost_of_transport: 0.1516776305428828
  torque_cost: 60.788854473899157
  zero_dynamics_eigenvalue: 0.71080973499875721
  impact_friction_ratio: 0.21172508704097226
  liftoff_velocity: 0.40426246672849087
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0 m) (step 0.245 m, degree 5, started from the neighbouring load's rabbit_0.24.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 60.7888
  max_constraint_violation: 3.00727e-07
  feasible: true
  evaluations: 507
  seconds: 0.465277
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
  constraint.periodicity: -7.03736e-08
  constraint.eigenvalue: -0.18919
  constraint.phase_velocity: -3.3824
  constraint.torque_q31: -0.997318
  constraint.torque_q32: -0.998268
  constraint.torque_q41: -0.99961
  constraint.torque_q42: -0.990657
  constraint.normal_force: -0.444838
  constraint.friction+: -0.278969
  constraint.friction-: -0.347239
  constraint.clearance: 3.00727e-07
  constraint.clearance_mid: -3.26679
  constraint.swing_descent: -5.43429
  constraint.impact_friction+: -0.794121
  constraint.impact_friction-: -0.379854
  constraint.liftoff: -0.341072
