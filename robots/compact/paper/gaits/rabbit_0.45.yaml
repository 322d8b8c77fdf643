format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 10
  load_position: 0.17999999999999999
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.34659345657835505
  theta_minus: 0.35580250803266072
bezier:
  degree: 5
  coefficients:
    q31: [-0.6822813923016946, -0.81794715366479809, -0.2697641629764938, 0.036543351850770914, -0.077718352002863519, 0.10110570314548589]
    q32: [0.10110570314548589, -0.028658801736389183, -0.030004576343742737, -0.59331992235368347, -1.038215518958383, -0.6822813923016946]
    q41: [0.16579426842576822, 0.51227327433102254, 1.7949819292400701e-22, 0, 0.0026292790157748307, 0.017341964507512207]
    q42: [0.017341964507512207, 0.30845482536615981, 1.0633495970107874, 1.2128424658748793, 0.77624400947028338, 0.16579426842576822]
properties:
  dtheta_plus: 1.0093981679373965
  step_length: 0.45333333333333331
  step_duration: 1.0132399924396827
  speed: 0.44740963317268578
  max_abs_torque: 35.489297106866687
  min_normal_force_mg: 0.54008669342179527
  max_friction_ratio: 0.59999998272263366
  swing_clearance_mid: 0.088450192950064066
  cost_of_transport: 0.11977553922032674
  torque_cost: 546.42365096417336
  zero_dynamics_eigenvalue: 0.5565164838856459
  impact_friction_ratio: 0.33639713399973903
  liftoff_velocity: 0.35939119735567798
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact/paper --design-load 10 (step 0.453333 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: e4d74ab-dirty
  date: 2026-12-22T08:18:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 546.423
  max_constraint_violation: 9.03585e-07
  feasible: true
  evaluations: 3162
  seconds: 0.568775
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
  constraint.periodicity: -9.03585e-07
  constraint.eigenvalue: -0.343484
  constraint.phase_velocity: -3.51839
  constraint.torque_q31: -0.952813
  constraint.torque_q32: -0.944023
  constraint.torque_q41: -0.989769
  constraint.torque_q42: -0.997555
  constraint.normal_force: -0.340086
  constraint.friction+: 2.73053e-07
  constraint.friction-: -0.429977
  constraint.clearance: -2.26819e-08
  constraint.clearance_mid: -1.15732
  constraint.swing_descent: -2.69993
  constraint.impact_friction+: -0.887525
  constraint.impact_friction-: -0.249845
  constraint.liftoff: -0.202159
