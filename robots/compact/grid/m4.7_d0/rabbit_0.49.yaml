format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.39047123221700886
  theta_minus: 0.38287851996202882
bezier:
  degree: 5
  coefficients:
    q31: [-0.84879443058034421, -0.75105131643094136, -0.27016451992693635, -0.36018390431305169, -0.60724999933334778, -0.10763807507404766]
    q32: [-0.10763807507404766, 0.30940494551191899, 0.71818304056403148, -1.4972816892398944, -1.3150789414421424, -0.84879443058034421]
    q41: [0.18120330902601611, 0.37083446490393235, 0, 5.8986474474283018e-17, 0.67294294190416648, 0.24016969043173497]
    q42: [0.24016969043173497, -0.23391828300530038, 0, 1.6690071560850108, 0.88555302943533531, 0.18120330902601611]
properties:
  dtheta_plus: 1.6552688511511913
  step_length: 0.495
  step_duration: 0.79742157309494188
  speed: 0.62075070038400471
  max_abs_torque: 40.002262969376332
  min_normal_force_mg: 0.82224013045002009
  max_friction_ratio: 0.39115388497357895
  swing_clearance_mid: 0.05089849801158719
  cost_of_transport: 0.174225751985672
  torque_cost: 447.39655996892594
  zero_dynamics_eigenvalue: 0.64497646630550654
  impact_friction_ratio: 0.39392030545299472
  liftoff_velocity: 0.46633914737482801
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0 m) (step 0.495 m, degree 5, started from the neighbouring load's rabbit_0.49.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 447.394
  max_constraint_violation: 3.52587e-06
  feasible: true
  evaluations: 548
  seconds: 0.175348
  nlopt_status: 3
  settings.step_length: 0.495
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
  constraint.periodicity: -3.52587e-06
  constraint.eigenvalue: -0.255024
  constraint.phase_velocity: -7.50659
  constraint.torque_q31: -0.92888
  constraint.torque_q32: -0.987903
  constraint.torque_q41: -0.982525
  constraint.torque_q42: -0.996188
  constraint.normal_force: -0.622239
  constraint.friction+: -0.171722
  constraint.friction-: -0.250196
  constraint.clearance: 6.34263e-07
  constraint.clearance_mid: -0.241427
  constraint.swing_descent: -1.73719
  constraint.impact_friction+: -0.924758
  constraint.impact_friction-: -0.19174
  constraint.liftoff: -0.194424
