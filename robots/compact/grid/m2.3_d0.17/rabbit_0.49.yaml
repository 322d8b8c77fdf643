format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.39047360143707976
  theta_minus: 0.38335066188685335
bezier:
  degree: 5
  coefficients:
    q31: [-0.80406678237677343, -0.72398343317456004, -0.22305220356089075, -0.30981927934226233, -0.55345375188111068, -0.058928765789783899]
    q32: [-0.058928765789783899, 0.3507603039921201, 0.7551778091439697, -1.4265651400888062, -1.260476969160724, -0.80406678237677343]
    q41: [0.19563506681819626, 0.41614583585526094, 9.2629511408480556e-17, 0, 0.66445253349599975, 0.24817237043213103]
    q42: [0.24817237043213103, -0.21130456467588071, 5.1303554770441493e-16, 1.6576880557621603, 0.88130736224916317, 0.19563506681819626]
properties:
  dtheta_plus: 1.6503872811208835
  step_length: 0.49500000000000005
  step_duration: 0.80264120783318349
  speed: 0.61671391297776246
  max_abs_torque: 40.973094640229348
  min_normal_force_mg: 0.78349080453093845
  max_friction_ratio: 0.38780510160261333
  swing_clearance_mid: 0.051079110729274901
  cost_of_transport: 0.16941440279119674
  torque_cost: 421.90792287197468
  zero_dynamics_eigenvalue: 0.63679057905558489
  impact_friction_ratio: 0.39611807614799321
  liftoff_velocity: 0.45441549297218059
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.17 m) (step 0.495 m, degree 5, started from the neighbouring load's rabbit_0.49.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 421.906
  max_constraint_violation: 4.04012e-06
  feasible: true
  evaluations: 649
  seconds: 0.431117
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
  constraint.periodicity: -4.04012e-06
  constraint.eigenvalue: -0.263209
  constraint.phase_velocity: -7.23717
  constraint.torque_q31: -0.925386
  constraint.torque_q32: -0.988091
  constraint.torque_q41: -0.983247
  constraint.torque_q42: -0.996462
  constraint.normal_force: -0.58349
  constraint.friction+: -0.166253
  constraint.friction-: -0.237109
  constraint.clearance: 6.74043e-07
  constraint.clearance_mid: -0.245832
  constraint.swing_descent: -1.75533
  constraint.impact_friction+: -0.926107
  constraint.impact_friction-: -0.189552
  constraint.liftoff: -0.182903
