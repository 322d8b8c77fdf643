format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1467538888932351
  theta_minus: 0.45049118675413946
bezier:
  degree: 5
  coefficients:
    q31: [-0.1409317390527538, 0.07307453949975079, 0.15896776870331469, 0.23042455105520965, 0.23093415140421703, 0.23642254723349182]
    q32: [0.23642254723349182, 0.13428284627138815, -0.26187442192869897, -0.69055601348239204, -0.40120488723354419, -0.1409317390527538]
    q41: [0.14897386469954929, -0.030658173765812757, 0, 1.8073099974789889e-16, 0.31369978396037335, 0.58875544342180719]
    q42: [0.58875544342180719, 0.98008379289798353, 1.8, 1.8, 0.94921464885398887, 0.14897386469954929]
properties:
  dtheta_plus: 1.0226824074745917
  step_length: 0.45000000000000001
  step_height: -0.10000000000000001
  step_duration: 0.59518745506094528
  speed: 0.75606432254846745
  max_abs_torque: 12.27864939010133
  min_normal_force_mg: 0.19855756274115066
  max_friction_ratio: 0.44635578920504776
  swing_clearance_mid: 0.22460147918163076
  cost_of_transport: 0.13281218744849671
  torque_cost: 66.851021157274957
  zero_dynamics_eigenvalue: 0.35522940444115725
  impact_friction_ratio: 0.27008063029426327
  liftoff_velocity: 0.76802538129844622
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 66.8508
  max_constraint_violation: 5.26292e-06
  feasible: true
  evaluations: 562
  seconds: 0.0894642
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -5.26292e-06
  constraint.eigenvalue: -0.544771
  constraint.phase_velocity: -12.6513
  constraint.torque_q31: -0.998126
  constraint.torque_q32: -0.993299
  constraint.torque_q41: -0.999207
  constraint.torque_q42: -0.993821
  constraint.normal_force: 4.96339e-06
  constraint.friction+: -0.0379004
  constraint.friction-: -0.184383
  constraint.clearance: -3.48083e-07
  constraint.corner_previous_front: -0.278541
  constraint.corner_current_front: -3.16768
  constraint.clearance_mid: -3.49203
  constraint.swing_descent: -5.11611
  constraint.impact_friction+: -0.839984
  constraint.impact_friction-: -0.318507
  constraint.liftoff: -0.379318
