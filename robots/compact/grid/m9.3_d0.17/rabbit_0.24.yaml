format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.17404614686697401
  theta_minus: 0.20115532335965164
bezier:
  degree: 5
  coefficients:
    q31: [-0.31682469760552495, -0.059799084221676957, 0.039024069286311316, 0.0045514447247574962, 0.071948119230646243, 0.11739927842627372]
    q32: [0.11739927842627372, 0.066447240792512283, -0.29643111712610537, -0.96064607280059811, -0.81573573289821122, -0.31682469760552495]
    q41: [0.24542597312649519, -0.04780021816946331, 2.6996087711093291e-20, 2.2739490746372792e-16, 1.7698123927882585e-19, 0.13730260626925117]
    q42: [0.13730260626925117, 0.38193985964571836, 1.8, 1.7999999999999998, 1.3909509634004433, 0.24542597312649519]
properties:
  dtheta_plus: 0.89192727471804434
  step_length: 0.245
  step_duration: 0.66277920294280868
  speed: 0.3696555337164692
  max_abs_torque: 15.720388711253428
  min_normal_force_mg: 0.71849389347645465
  max_friction_ratio: 0.28932259778935887
  swing_clearance_mid: 0.17487194693173563
  cost_of_transport: 0.16044515567021689
  torque_cost: 69.288406788568381
  zero_dynamics_eigenvalue: 0.71447515106935289
  impact_friction_ratio: 0.20907932323259951
  liftoff_velocity: 0.39755504524420249
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.17 m) (step 0.245 m, degree 5, started from the neighbouring load's rabbit_0.24.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 69.2885
  max_constraint_violation: 4.66227e-07
  feasible: true
  evaluations: 598
  seconds: 0.199067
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
  constraint.periodicity: 4.66227e-07
  constraint.eigenvalue: -0.185525
  constraint.phase_velocity: -2.85905
  constraint.torque_q31: -0.997499
  constraint.torque_q32: -0.997963
  constraint.torque_q41: -0.999459
  constraint.torque_q42: -0.989016
  constraint.normal_force: -0.518495
  constraint.friction+: -0.278786
  constraint.friction-: -0.380113
  constraint.clearance: 3.76766e-07
  constraint.clearance_mid: -3.26517
  constraint.swing_descent: -5.26821
  constraint.impact_friction+: -0.791955
  constraint.impact_friction-: -0.382647
  constraint.liftoff: -0.324239
