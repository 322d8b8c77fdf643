format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.39078561289427183
  theta_minus: 0.38316998947688902
bezier:
  degree: 5
  coefficients:
    q31: [-0.77830653333528887, -0.70056695863548102, -0.19826216246797732, -0.29151390896748569, -0.53035850750891611, -0.034650846040563454]
    q32: [-0.034650846040563454, 0.37824563348343376, 0.78529469390427142, -1.414264333160109, -1.2334209827707032, -0.77830653333528887]
    q41: [0.19689599298558744, 0.42353700575086761, 1.1730400617791169e-16, 2.8510471554191833e-16, 0.66936957845894185, 0.25238718674085414]
    q42: [0.25238718674085414, -0.21064674134241657, 8.3823768022325782e-21, 1.6629546365051175, 0.87547666746471564, 0.19689599298558744]
properties:
  dtheta_plus: 1.6559057159935608
  step_length: 0.495
  step_duration: 0.80510879571412486
  speed: 0.61482373889722453
  max_abs_torque: 41.576764091013189
  min_normal_force_mg: 0.78497990280280006
  max_friction_ratio: 0.3833917305464572
  swing_clearance_mid: 0.051149031944233314
  cost_of_transport: 0.17192220901176772
  torque_cost: 429.2497483356621
  zero_dynamics_eigenvalue: 0.63955952466131927
  impact_friction_ratio: 0.39635851947887313
  liftoff_velocity: 0.44975255717710072
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.33 m) (step 0.495 m, degree 5, started from the neighbouring load's rabbit_0.49.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 429.247
  max_constraint_violation: 4.63241e-06
  feasible: true
  evaluations: 631
  seconds: 0.207259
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
  constraint.periodicity: -4.63241e-06
  constraint.eigenvalue: -0.26044
  constraint.phase_velocity: -7.10489
  constraint.torque_q31: -0.923171
  constraint.torque_q32: -0.987908
  constraint.torque_q41: -0.982073
  constraint.torque_q42: -0.996323
  constraint.normal_force: -0.584979
  constraint.friction+: -0.170033
  constraint.friction-: -0.238414
  constraint.clearance: 6.90916e-07
  constraint.clearance_mid: -0.247537
  constraint.swing_descent: -1.75891
  constraint.impact_friction+: -0.926254
  constraint.impact_friction-: -0.189313
  constraint.liftoff: -0.178426
