format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.35172307941753517
  theta_minus: 0.35239036649586891
bezier:
  degree: 5
  coefficients:
    q31: [-0.78612247197253304, -0.67266193261654905, -0.23475660763076217, -0.29762903407523883, -0.48358039559608157, -0.079030046411356747]
    q32: [-0.079030046411356747, 0.23432793792836376, 0.68409662794147907, -1.3015857698703464, -1.2536950530082593, -0.78612247197253304]
    q41: [0.18340505275769786, 0.29418762266466936, 3.3005826094938726e-17, 1.9563558256415275e-16, 0.49638689946490416, 0.17794729127196329]
    q42: [0.17794729127196329, -0.14017297125246547, 2.1063565480745806e-07, 1.51121664907202, 0.98651885005853857, 0.18340505275769786]
properties:
  dtheta_plus: 1.4483420172935972
  step_length: 0.45333333333333331
  step_duration: 0.83047401658684039
  speed: 0.54587298853308497
  max_abs_torque: 35.268810920638899
  min_normal_force_mg: 0.81314850005201122
  max_friction_ratio: 0.40282891852696434
  swing_clearance_mid: 0.050174101753122313
  cost_of_transport: 0.14620062448306581
  torque_cost: 372.19578101992556
  zero_dynamics_eigenvalue: 0.6224894881398636
  impact_friction_ratio: 0.35790803837992891
  liftoff_velocity: 0.45540628154946267
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0 m) (step 0.453333 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 372.189
  max_constraint_violation: 9.9954e-06
  feasible: true
  evaluations: 1317
  seconds: 0.419548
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
  constraint.periodicity: -9.9954e-06
  constraint.eigenvalue: -0.277511
  constraint.phase_velocity: -5.36206
  constraint.torque_q31: -0.944715
  constraint.torque_q32: -0.987882
  constraint.torque_q41: -0.993165
  constraint.torque_q42: -0.997291
  constraint.normal_force: -0.613144
  constraint.friction+: -0.160329
  constraint.friction-: -0.343321
  constraint.clearance: -2.64645e-07
  constraint.clearance_mid: -0.223759
  constraint.swing_descent: -1.78059
  constraint.impact_friction+: -0.901883
  constraint.impact_friction-: -0.227933
  constraint.liftoff: -0.216842
