format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.35105387884220962
  theta_minus: 0.35348280987492608
bezier:
  degree: 5
  coefficients:
    q31: [-0.73421615347746516, -0.65131026222049704, -0.18624704458308644, -0.23500467566926131, -0.40936570613390477, -0.019518248817895045]
    q32: [-0.019518248817895045, 0.27025889027159783, 0.70626731367939266, -1.2193004539418772, -1.1716299857038239, -0.73421615347746516]
    q41: [0.202186957828459, 0.36005765901406056, 8.2136890774367911e-17, 1.3632211780581754e-16, 0.47311950833569522, 0.18357246952198344]
    q42: [0.18357246952198344, -0.097088397018050304, 0, 1.5162113165988476, 0.94913016731825317, 0.202186957828459]
properties:
  dtheta_plus: 1.4256187468054622
  step_length: 0.45333333333333325
  step_duration: 0.83503080625240567
  speed: 0.5428941422746788
  max_abs_torque: 34.81964460606207
  min_normal_force_mg: 0.69441436829250447
  max_friction_ratio: 0.40943550948844404
  swing_clearance_mid: 0.050317214777715447
  cost_of_transport: 0.13625494387852558
  torque_cost: 327.86498496615707
  zero_dynamics_eigenvalue: 0.60570642474450731
  impact_friction_ratio: 0.3618379378421463
  liftoff_velocity: 0.44200580018369789
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.17 m) (step 0.453333 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 327.863
  max_constraint_violation: 4.14338e-06
  feasible: true
  evaluations: 700
  seconds: 0.206407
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
  constraint.periodicity: -4.14338e-06
  constraint.eigenvalue: -0.294294
  constraint.phase_velocity: -5.19261
  constraint.torque_q31: -0.946115
  constraint.torque_q32: -0.98909
  constraint.torque_q41: -0.99476
  constraint.torque_q42: -0.997829
  constraint.normal_force: -0.494413
  constraint.friction+: -0.13233
  constraint.friction-: -0.312838
  constraint.clearance: 6.81313e-07
  constraint.clearance_mid: -0.227249
  constraint.swing_descent: -1.87718
  constraint.impact_friction+: -0.90445
  constraint.impact_friction-: -0.223952
  constraint.liftoff: -0.202174
