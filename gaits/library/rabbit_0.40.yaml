format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23402128579554582
  theta_minus: 0.27415061931319851
bezier:
  degree: 5
  coefficients:
    q31: [-0.48702302930686453, -0.32850589237759953, -0.18564512372544784, 0.10954672864060525, 0.039352024861876875, 0.13883778820799592]
    q32: [0.13883778820799592, 0.15590660938798248, 0.021081156493764346, -0.6895635319377128, -0.79545858865104258, -0.48702302930686453]
    q41: [0.29415205224036178, 0.15772355196520338, 5.4709832969804194e-17, 0, 1.5877271897889183e-16, 0.058774227428129537]
    q42: [0.058774227428129537, 0.172607308768367, 0.59697227662134411, 1.8, 1.111834160570633, 0.29415205224036178]
properties:
  dtheta_plus: 0.94528317146393159
  step_length: 0.39999999999999997
  step_duration: 0.83306276626796238
  speed: 0.48015589724644619
  max_abs_torque: 18.16484001628482
  min_normal_force_mg: 0.70503302511159216
  max_friction_ratio: 0.38515148294154905
  swing_clearance_mid: 0.11105947787322257
  cost_of_transport: 0.11910174949228756
  torque_cost: 148.62671416909507
  zero_dynamics_eigenvalue: 0.65468070545643375
  impact_friction_ratio: 0.41698632216869036
  liftoff_velocity: 0.42958962019862501
provenance:
  command: rcbf gait library --out gaits/library (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: d53ae2a-dirty
  date: 2026-12-13T12:38:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 148.626
  max_constraint_violation: 2.74311e-06
  feasible: true
  evaluations: 735
  seconds: 0.29571
  nlopt_status: 3
  settings.step_length: 0.4
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.02
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -2.74311e-06
  constraint.eigenvalue: -0.245319
  constraint.phase_velocity: -3.47826
  constraint.torque_q31: -0.985335
  constraint.torque_q32: -0.989761
  constraint.torque_q41: -0.99461
  constraint.torque_q42: -0.997243
  constraint.normal_force: -0.505032
  constraint.friction+: -0.151475
  constraint.friction-: -0.346995
  constraint.clearance: -0.124879
  constraint.clearance_mid: -1.22119
  constraint.swing_descent: -8.02621
  constraint.impact_friction+: -0.93865
  constraint.impact_friction-: -0.168917
  constraint.liftoff: -0.341171
