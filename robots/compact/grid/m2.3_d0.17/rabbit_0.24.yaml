format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.17292338498437668
  theta_minus: 0.2024314192683358
bezier:
  degree: 5
  coefficients:
    q31: [-0.31895246863082033, -0.075376356590546728, 0.023488825982152725, 0.018359573322731349, 0.084212734613851217, 0.11809185097028693]
    q32: [0.11809185097028693, 0.0613943823323417, -0.34820280125683212, -0.93607470780729818, -0.77010698374961661, -0.31895246863082033]
    q41: [0.25583730385219239, -0.020535561256121604, 2.4407036309116575e-20, 2.411417012925612e-17, 2.4383894365713489e-20, 0.14283582441437065]
    q42: [0.14283582441437065, 0.39012488451443639, 1.8, 1.8, 1.3069151362154108, 0.25583730385219239]
properties:
  dtheta_plus: 0.91002938531543076
  step_length: 0.24499999999999994
  step_duration: 0.62786202349654319
  speed: 0.39021312140460879
  max_abs_torque: 12.689898381154231
  min_normal_force_mg: 0.61892597736586052
  max_friction_ratio: 0.30842937321218505
  swing_clearance_mid: 0.17134137895746915
  cost_of_transport: 0.13835066647198352
  torque_cost: 56.342324348416938
  zero_dynamics_eigenvalue: 0.70198029186070199
  impact_friction_ratio: 0.21933232710682932
  liftoff_velocity: 0.40624388052803784
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.17 m) (step 0.245 m, degree 5, started from the neighbouring load's rabbit_0.24.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 56.3418
  max_constraint_violation: 4.26554e-06
  feasible: true
  evaluations: 558
  seconds: 0.18322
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
  constraint.periodicity: -4.26554e-06
  constraint.eigenvalue: -0.19802
  constraint.phase_velocity: -3.54567
  constraint.torque_q31: -0.997479
  constraint.torque_q32: -0.998449
  constraint.torque_q41: -0.999106
  constraint.torque_q42: -0.992843
  constraint.normal_force: -0.418921
  constraint.friction+: -0.217718
  constraint.friction-: -0.334318
  constraint.clearance: -4.41053e-07
  constraint.clearance_mid: -3.17906
  constraint.swing_descent: -5.24462
  constraint.impact_friction+: -0.800308
  constraint.impact_friction-: -0.371829
  constraint.liftoff: -0.327657
