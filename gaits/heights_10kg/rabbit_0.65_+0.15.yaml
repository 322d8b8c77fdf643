format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50849341883146104
  theta_minus: 0.42292049180115626
bezier:
  degree: 5
  coefficients:
    q31: [-1.646946599163053, -2.5143715169965182, -1.2213145588514744, 0.49190105368577058, -0.17265512189635218, -0.17986338021128251]
    q32: [-0.17986338021128251, -0.26997058061301249, 0.77471284121366157, -0.73761178605500799, -1.4197875689853681, -1.646946599163053]
    q41: [1.1926672469495829, 1.654370062938668, 0, 0, 1.0290528608528506, 0.12132863031127661]
    q42: [0.12132863031127661, -0.94895362069631384, 1.8, 1.465757523559466, 1.8, 1.1926672469495829]
properties:
  dtheta_plus: 0.81737210208934052
  step_length: 0.65000000000000013
  step_height: 0.14999999999999999
  step_duration: 1.3601976177466868
  speed: 0.47787173828226137
  max_abs_torque: 134.71709978647243
  min_normal_force_mg: 0.43707473677857267
  max_friction_ratio: 0.45546063777139939
  swing_clearance_mid: 0.28074374657355594
  cost_of_transport: 0.71449427537899335
  torque_cost: 9336.4381338993771
  zero_dynamics_eigenvalue: 0.39145945300674428
  impact_friction_ratio: 0.21015378710507288
  liftoff_velocity: 0.046205503429667755
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9336.44
  max_constraint_violation: 1.47894e-06
  feasible: true
  evaluations: 2363
  seconds: 0.709216
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -1.47894e-06
  constraint.eigenvalue: -0.508541
  constraint.phase_velocity: -3.68714
  constraint.torque_q31: -0.647334
  constraint.torque_q32: -0.794273
  constraint.torque_q41: -0.193389
  constraint.torque_q42: -0.957059
  constraint.normal_force: -0.237074
  constraint.friction+: -0.295163
  constraint.friction-: -0.087911
  constraint.clearance: -6.55032e-14
  constraint.corner_current_back: -3.44942
  constraint.corner_target_near: -0.114633
  constraint.clearance_mid: -4.61487
  constraint.swing_descent: -9.61307
  constraint.impact_friction+: -0.694973
  constraint.impact_friction-: -0.28365
  constraint.liftoff: -0.0471217
