format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.3436050116491306
  theta_minus: 0.36025840125093306
bezier:
  degree: 5
  coefficients:
    q31: [-0.75807547034630329, -0.82811255960001051, -0.30436419617825394, -0.034962336968128033, -0.18339987509012662, 0.032721557277876512]
    q32: [0.032721557277876512, 0.027824660594402528, -0.1295818600114115, -0.58855440347741983, -1.1412096061943902, -0.75807547034630329]
    q41: [0.23411472442778716, 0.52049377496725924, 0, 0, 0.13868714582800826, 0.07482239827004987]
    q42: [0.07482239827004987, 0.19643139552318922, 1.0515311500741287, 1.2160819879237474, 1.0994105534091949, 0.23411472442778716]
properties:
  dtheta_plus: 1.1049644661993399
  step_length: 0.45333333333333337
  step_duration: 0.93168025329489579
  speed: 0.48657608844892425
  max_abs_torque: 32.839416095090868
  min_normal_force_mg: 0.3791261968356392
  max_friction_ratio: 0.59996492762649756
  swing_clearance_mid: 0.096732824861199662
  cost_of_transport: 0.10837617689265915
  torque_cost: 345.09105860220933
  zero_dynamics_eigenvalue: 0.52760188680202269
  impact_friction_ratio: 0.36929309533932569
  liftoff_velocity: 0.385508920911518
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact (step 0.453333 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 345.088
  max_constraint_violation: 4.56925e-06
  feasible: true
  evaluations: 1670
  seconds: 0.823427
  nlopt_status: 3
  settings.step_length: 0.453333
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
  constraint.periodicity: -4.56925e-06
  constraint.eigenvalue: -0.372398
  constraint.phase_velocity: -4.59165
  constraint.torque_q31: -0.965149
  constraint.torque_q32: -0.952069
  constraint.torque_q41: -0.996136
  constraint.torque_q42: -0.999661
  constraint.normal_force: -0.179124
  constraint.friction+: -1.24513e-05
  constraint.friction-: -0.356818
  constraint.clearance: -0.00285475
  constraint.clearance_mid: -1.35934
  constraint.swing_descent: -1.98452
  constraint.impact_friction+: -0.909272
  constraint.impact_friction-: -0.216421
  constraint.liftoff: -0.204376
