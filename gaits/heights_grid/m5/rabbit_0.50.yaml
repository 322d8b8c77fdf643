format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30438912436199927
  theta_minus: 0.33452230699566854
bezier:
  degree: 5
  coefficients:
    q31: [-0.67416072095860136, -0.64998260330466728, -0.29946049198063041, 0.23321614639187674, -0.039332494429024409, 0.092999141568054611]
    q32: [0.092999141568054611, 0.045648214188722606, -0.28892983556758833, 0.056571410473948071, -0.99394776606662749, -0.67416072095860136]
    q41: [0.28317876133068137, 0.30004557844595453, 2.2234614865425384e-21, 0, 2.7528570785764761e-21, 0.026681898992705008]
    q42: [0.026681898992705008, 0.14633289487092671, 1.7498827796562615, 0.26261640179675344, 1.1734151770334611, 0.28317876133068137]
properties:
  dtheta_plus: 0.92134904240897586
  step_length: 0.50000000000000011
  step_duration: 1.0473571465192162
  speed: 0.47739207362235386
  max_abs_torque: 35.873762412860444
  min_normal_force_mg: 0.51914547288812851
  max_friction_ratio: 0.49999993647233343
  swing_clearance_mid: 0.10621592260030727
  cost_of_transport: 0.12847527746343645
  torque_cost: 402.37863332098459
  zero_dynamics_eigenvalue: 0.58681702436841432
  impact_friction_ratio: 0.44394933148191967
  liftoff_velocity: 0.42034147240686714
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 402.377
  max_constraint_violation: 1.89706e-06
  feasible: true
  evaluations: 3009
  seconds: 0.795259
  nlopt_status: 3
  settings.step_length: 0.5
  settings.speed: free
  settings.speed_min: 0.3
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
  constraint.periodicity: -1.89706e-06
  constraint.eigenvalue: -0.313183
  constraint.phase_velocity: -2.92909
  constraint.torque_q31: -0.968954
  constraint.torque_q32: -0.942803
  constraint.torque_q41: -0.993092
  constraint.torque_q42: -0.959404
  constraint.normal_force: -0.319144
  constraint.friction+: 3.22077e-07
  constraint.friction-: -0.31507
  constraint.torso: -0.567453
  constraint.clearance: -0.000244873
  constraint.clearance_mid: -1.12432
  constraint.swing_descent: -2.72811
  constraint.impact_friction+: -0.86275
  constraint.impact_friction-: -0.0512292
  constraint.liftoff: -0.294937
  constraint.speed_min: -0.591324
