format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.17246151494908399
  theta_minus: 0.20295432023313795
bezier:
  degree: 5
  coefficients:
    q31: [-0.31955090089663574, -0.081543570626062184, 0.019048674205987565, 0.023624334571233935, 0.088969039078500858, 0.11864864606512768]
    q32: [0.11864864606512768, 0.059569026574629473, -0.36464613059203832, -0.92648681759895135, -0.75319718715237849, -0.31955090089663574]
    q41: [0.25991817971501607, -0.0091428784647721306, 0, 7.7321032639010401e-21, 0, 0.14491545013701398]
    q42: [0.14491545013701398, 0.3936987048898124, 1.8, 1.8, 1.2767960293644549, 0.25991817971501607]
properties:
  dtheta_plus: 0.91671069119804738
  step_length: 0.245
  step_duration: 0.61602948108391253
  speed: 0.39770823884746398
  max_abs_torque: 11.604079222425518
  min_normal_force_mg: 0.58959596704691453
  max_friction_ratio: 0.31658480594131239
  swing_clearance_mid: 0.17017968829380112
  cost_of_transport: 0.13121292189691047
  torque_cost: 52.616245700907236
  zero_dynamics_eigenvalue: 0.69657811504450828
  impact_friction_ratio: 0.22385328261727444
  liftoff_velocity: 0.40906768068346822
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact (step 0.245 m, degree 5, started from rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 52.6158
  max_constraint_violation: 4.18605e-06
  feasible: true
  evaluations: 515
  seconds: 0.168657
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
  constraint.periodicity: -4.18605e-06
  constraint.eigenvalue: -0.203422
  constraint.phase_velocity: -3.80815
  constraint.torque_q31: -0.997483
  constraint.torque_q32: -0.998605
  constraint.torque_q41: -0.998963
  constraint.torque_q42: -0.994015
  constraint.normal_force: -0.389591
  constraint.friction+: -0.19748
  constraint.friction-: -0.320556
  constraint.clearance: -4.25649e-07
  constraint.clearance_mid: -3.15072
  constraint.swing_descent: -5.22872
  constraint.impact_friction+: -0.803956
  constraint.impact_friction-: -0.367062
  constraint.liftoff: -0.328189
