format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.39317250592258057
  theta_minus: 0.38096526284579357
bezier:
  degree: 5
  coefficients:
    q31: [-0.67998445830875132, -0.59244731541841023, -0.10510150005390143, -0.24757780305954658, -0.47205416721068882, 0.045916656605378137]
    q32: [0.045916656605378137, 0.49633084085639062, 0.9360376640068, -1.4463181129811764, -1.1472867248134384, -0.67998445830875132]
    q41: [0.18204834628496216, 0.40667348424282118, 0, 0, 0.71950602449085943, 0.27038676888184149]
    q42: [0.27038676888184149, -0.24611235658022418, 0, 1.7197673993154661, 0.83926307478088247, 0.18204834628496216]
properties:
  dtheta_plus: 1.7237571216052772
  step_length: 0.495
  step_duration: 0.80800783862026859
  speed: 0.61261781920983349
  max_abs_torque: 46.65619893960298
  min_normal_force_mg: 0.87144589592841204
  max_friction_ratio: 0.36106988339447704
  swing_clearance_mid: 0.051421983470496535
  cost_of_transport: 0.20662070706872307
  torque_cost: 559.38339790185455
  zero_dynamics_eigenvalue: 0.67694740294438183
  impact_friction_ratio: 0.39419837758535559
  liftoff_velocity: 0.43568641033216776
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.5 m) (step 0.495 m, degree 5, started from the neighbouring load's rabbit_0.49.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 559.38
  max_constraint_violation: 4.99404e-06
  feasible: true
  evaluations: 532
  seconds: 0.171666
  nlopt_status: 3
  settings.step_length: 0.495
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
  constraint.periodicity: -4.99404e-06
  constraint.eigenvalue: -0.223053
  constraint.phase_velocity: -6.74423
  constraint.torque_q31: -0.903252
  constraint.torque_q32: -0.984566
  constraint.torque_q41: -0.966976
  constraint.torque_q42: -0.994336
  constraint.normal_force: -0.671444
  constraint.friction+: -0.209984
  constraint.friction-: -0.276474
  constraint.clearance: 6.11406e-07
  constraint.clearance_mid: -0.254195
  constraint.swing_descent: -1.7567
  constraint.impact_friction+: -0.924929
  constraint.impact_friction-: -0.191463
  constraint.liftoff: -0.161694
