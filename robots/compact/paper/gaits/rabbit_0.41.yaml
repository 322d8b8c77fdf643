format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 10
  load_position: 0.17999999999999999
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.31189960679412415
  theta_minus: 0.32375502625369768
bezier:
  degree: 5
  coefficients:
    q31: [-0.60138382074463292, -0.54638611694611838, -0.062468438159346489, -0.031906975000364601, -0.060196824745661001, 0.11655253588086856]
    q32: [0.11655253588086856, 0.058047226264662861, 0.79595739271655264, -0.73566851982325021, -1.0414778992434282, -0.60138382074463292]
    q41: [0.17957468960813275, 0.26377740612670092, 0, 1.8655225916089921e-17, 0.0032224239645137825, 0.028764707792094078]
    q42: [0.028764707792094078, 0.27834158493489763, 0, 1.1997309823043179, 1.039947651464084, 0.17957468960813275]
properties:
  dtheta_plus: 1.0399642398229088
  step_length: 0.41166666666666663
  step_duration: 1.0369593169466058
  speed: 0.39699403818352869
  max_abs_torque: 26.018701315827379
  min_normal_force_mg: 0.62191249668395721
  max_friction_ratio: 0.55023677378044322
  swing_clearance_mid: 0.054258469413512977
  cost_of_transport: 0.11076377156513796
  torque_cost: 301.96300563268017
  zero_dynamics_eigenvalue: 0.58903062809690487
  impact_friction_ratio: 0.32323163278097378
  liftoff_velocity: 0.37792925096403152
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact/paper --design-load 10 (step 0.411667 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: e4d74ab-dirty
  date: 2026-12-22T08:18:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 301.96
  max_constraint_violation: 3.94479e-06
  feasible: true
  evaluations: 972
  seconds: 0.171152
  nlopt_status: 3
  settings.step_length: 0.411667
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
  constraint.periodicity: -3.94479e-06
  constraint.eigenvalue: -0.310969
  constraint.phase_velocity: -1.62748
  constraint.torque_q31: -0.969912
  constraint.torque_q32: -0.97519
  constraint.torque_q41: -0.988738
  constraint.torque_q42: -0.999067
  constraint.normal_force: -0.42191
  constraint.friction+: -0.0309469
  constraint.friction-: -0.481058
  constraint.clearance: 1.04405e-06
  constraint.clearance_mid: -0.323377
  constraint.swing_descent: -2.07537
  constraint.impact_friction+: -0.87848
  constraint.impact_friction-: -0.263353
  constraint.liftoff: -0.221237
