format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.17266421649772506
  theta_minus: 0.20268417677369979
bezier:
  degree: 5
  coefficients:
    q31: [-0.31738001716335135, -0.075041058715850789, 0.021257325089334034, 0.01270802233642594, 0.085972166720967996, 0.12091477377728983]
    q32: [0.12091477377728983, 0.061984490981273767, -0.35020990091832765, -0.94882484126177769, -0.7647447326142166, -0.31738001716335135]
    q41: [0.25639556502599337, -0.01755887910462961, 6.6705340213479705e-21, 1.7725125132751805e-16, 3.8131685070591402e-20, 0.1410912950230894]
    q42: [0.1410912950230894, 0.39276515221156261, 1.7999999999999998, 1.8, 1.2930959952742946, 0.25639556502599337]
properties:
  dtheta_plus: 0.9108373512344845
  step_length: 0.245
  step_duration: 0.63245230944796771
  speed: 0.38738098721443015
  max_abs_torque: 12.74199910049146
  min_normal_force_mg: 0.62366279592204577
  max_friction_ratio: 0.30838050589524624
  swing_clearance_mid: 0.17064362438890723
  cost_of_transport: 0.1394970222486869
  torque_cost: 57.683108035492488
  zero_dynamics_eigenvalue: 0.70351689387409377
  impact_friction_ratio: 0.21810303723038152
  liftoff_velocity: 0.40615723778260215
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.5 m) (step 0.245 m, degree 5, started from the neighbouring load's rabbit_0.24.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 57.6825
  max_constraint_violation: 4.83523e-06
  feasible: true
  evaluations: 507
  seconds: 0.168276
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
  constraint.periodicity: -4.83523e-06
  constraint.eigenvalue: -0.196483
  constraint.phase_velocity: -3.395
  constraint.torque_q31: -0.997722
  constraint.torque_q32: -0.998405
  constraint.torque_q41: -0.999094
  constraint.torque_q42: -0.992784
  constraint.normal_force: -0.423657
  constraint.friction+: -0.21608
  constraint.friction-: -0.337111
  constraint.clearance: -4.23804e-07
  constraint.clearance_mid: -3.16204
  constraint.swing_descent: -5.22974
  constraint.impact_friction+: -0.799313
  constraint.impact_friction-: -0.373125
  constraint.liftoff: -0.322134
