format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.20442751705682899
  theta_minus: 0.23513606459212699
bezier:
  degree: 5
  coefficients:
    q31: [-0.36309911226903369, -0.12504358111290531, 0.017867028020488267, 0.0021595896619385131, 0.074218625556251069, 0.17275921205371533]
    q32: [0.17275921205371533, 0.16279698477868348, -0.092121807125734034, -0.96828387418009254, -0.8397703579050223, -0.36309911226903369]
    q41: [0.24463709199689077, 0.0056799713891259318, 1.7526978817103201e-16, 0.0022221368814195016, 9.0261103915676438e-19, 0.068195977127289586]
    q42: [0.068195977127289586, 0.25414479797008982, 1.4881718315323382, 1.8, 1.3188053439307181, 0.24463709199689077]
properties:
  dtheta_plus: 0.98832912034201725
  step_length: 0.28666666666666668
  step_duration: 0.73035405768431949
  speed: 0.39250369550294528
  max_abs_torque: 12.202543790941434
  min_normal_force_mg: 0.78905742979215077
  max_friction_ratio: 0.31709970299218559
  swing_clearance_mid: 0.15101087378260644
  cost_of_transport: 0.12585870250634587
  torque_cost: 71.382339814086819
  zero_dynamics_eigenvalue: 0.69534015922939341
  impact_friction_ratio: 0.24657161873700417
  liftoff_velocity: 0.3832574589591683
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.33 m) (step 0.286667 m, degree 5, started from the neighbouring load's rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 71.3807
  max_constraint_violation: 9.11866e-06
  feasible: true
  evaluations: 554
  seconds: 0.175257
  nlopt_status: 3
  settings.step_length: 0.286667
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
  constraint.periodicity: -9.11866e-06
  constraint.eigenvalue: -0.20466
  constraint.phase_velocity: -2.95079
  constraint.torque_q31: -0.996075
  constraint.torque_q32: -0.996764
  constraint.torque_q41: -0.99852
  constraint.torque_q42: -0.993382
  constraint.normal_force: -0.589049
  constraint.friction+: -0.240666
  constraint.friction-: -0.376586
  constraint.clearance: -1.78388e-06
  constraint.clearance_mid: -2.68319
  constraint.swing_descent: -3.89143
  constraint.impact_friction+: -0.821954
  constraint.impact_friction-: -0.343151
  constraint.liftoff: -0.276453
