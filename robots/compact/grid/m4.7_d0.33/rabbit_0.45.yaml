format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.35227399459471492
  theta_minus: 0.35231242950344943
bezier:
  degree: 5
  coefficients:
    q31: [-0.68201811802100265, -0.58782426040405222, -0.12300188615812692, -0.22213282635551329, -0.38725192565567923, 0.022727769635298822]
    q32: [0.022727769635298822, 0.33619374177155764, 0.80791055897727104, -1.2424048645209205, -1.1362535816963735, -0.68201811802100265]
    q41: [0.19463768891643818, 0.34715921770798153, 2.8690699989397663e-19, 1.098074306348396e-16, 0.50146433452759498, 0.19434556879525958]
    q42: [0.19434556879525958, -0.11509901763028516, 3.9726497654016051e-16, 1.5371260622414782, 0.93571781197881876, 0.19463768891643818]
properties:
  dtheta_plus: 1.4472203136558108
  step_length: 0.45333333333333325
  step_duration: 0.84525744216566523
  speed: 0.53632575203577171
  max_abs_torque: 36.825606699200172
  min_normal_force_mg: 0.72667000551397842
  max_friction_ratio: 0.39470655617126144
  swing_clearance_mid: 0.050682198911886578
  cost_of_transport: 0.15017773997474221
  torque_cost: 376.94727710755427
  zero_dynamics_eigenvalue: 0.62025977169110469
  impact_friction_ratio: 0.35998526112023799
  liftoff_velocity: 0.43800857349582728
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.33 m) (step 0.453333 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 376.945
  max_constraint_violation: 4.48403e-06
  feasible: true
  evaluations: 529
  seconds: 0.169223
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
  constraint.periodicity: -4.48403e-06
  constraint.eigenvalue: -0.27974
  constraint.phase_velocity: -4.80471
  constraint.torque_q31: -0.939727
  constraint.torque_q32: -0.986582
  constraint.torque_q41: -0.993282
  constraint.torque_q42: -0.997135
  constraint.normal_force: -0.526668
  constraint.friction+: -0.14918
  constraint.friction-: -0.34052
  constraint.clearance: 4.9209e-07
  constraint.clearance_mid: -0.236151
  constraint.swing_descent: -1.87198
  constraint.impact_friction+: -0.903242
  constraint.impact_friction-: -0.225828
  constraint.liftoff: -0.193044
