format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.3110225938613127
  theta_minus: 0.32484329824706243
bezier:
  degree: 5
  coefficients:
    q31: [-0.59416014438672471, -0.55323462939510371, -0.081298180076646062, -0.042570487821202263, -0.035472005607685778, 0.13136218950164222]
    q32: [0.13136218950164222, 0.071218089691666348, 0.7263746198335912, -0.78670362833690777, -0.99752186064733894, -0.59416014438672471]
    q41: [0.19362983482140927, 0.30798255438738381, 0, 1.2324074594760604e-16, 8.4137155448156914e-18, 0.029309701680326639]
    q42: [0.029309701680326639, 0.28800836599175411, 0, 1.259430317791804, 0.99602880844447439, 0.19362983482140927]
properties:
  dtheta_plus: 1.0426727660926809
  step_length: 0.41166666666666657
  step_duration: 0.98054985131972383
  speed: 0.41983247064145046
  max_abs_torque: 23.503868365274709
  min_normal_force_mg: 0.54120876051565292
  max_friction_ratio: 0.56186693027505397
  swing_clearance_mid: 0.052386590354340901
  cost_of_transport: 0.10112606565245338
  torque_cost: 257.84210358334786
  zero_dynamics_eigenvalue: 0.58414477652296182
  impact_friction_ratio: 0.32688346735917223
  liftoff_velocity: 0.37198803471134151
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.33 m) (step 0.411667 m, degree 5, started from the neighbouring load's rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 257.84
  max_constraint_violation: 4.48621e-06
  feasible: true
  evaluations: 549
  seconds: 0.173422
  nlopt_status: 3
  settings.step_length: 0.411667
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
  constraint.periodicity: -4.48621e-06
  constraint.eigenvalue: -0.315855
  constraint.phase_velocity: -2.2645
  constraint.torque_q31: -0.975447
  constraint.torque_q32: -0.983268
  constraint.torque_q41: -0.990422
  constraint.torque_q42: -0.999322
  constraint.normal_force: -0.341206
  constraint.friction+: -0.0206365
  constraint.friction-: -0.426138
  constraint.clearance: 9.1708e-07
  constraint.clearance_mid: -0.277722
  constraint.swing_descent: -2.15779
  constraint.impact_friction+: -0.881009
  constraint.impact_friction-: -0.259599
  constraint.liftoff: -0.215023
