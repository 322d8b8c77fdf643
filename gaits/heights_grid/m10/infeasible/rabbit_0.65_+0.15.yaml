format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.5092986864296758
  theta_minus: 0.42271086468700014
bezier:
  degree: 5
  coefficients:
    q31: [-1.5295975699287978, -2.0883880210512902, -0.3940138661945588, -0.1503497081392533, -0.35530247461022268, -0.071761232169788192]
    q32: [-0.071761232169788192, 0.17837949943880038, 1.4999999999904878, -1.2467351719102988, -1.4999999999686324, -1.5295975699287978]
    q41: [1.1935019190991194, 1.6102305056832213, 0, 0, 1.2183280768177884, 0.14184834581445213]
    q42: [0.14184834581445213, -1.0571613922090668, 1.8, 1.8, 1.7999999999977425, 1.1935019190991194]
properties:
  dtheta_plus: 0.88141705016394301
  step_length: 0.64999999999999991
  step_height: 0.14999999999999999
  step_duration: 441152.06801947043
  speed: 1.4734148315752923e-06
  max_abs_torque: 147.70289072187882
  min_normal_force_mg: 0.38405030442438426
  max_friction_ratio: 0.46667717750862819
  swing_clearance_mid: 0.32066879581628488
  cost_of_transport: 0.76776617583748041
  torque_cost: 1391615039.6289146
  zero_dynamics_eigenvalue: 0.44263468873717265
  impact_friction_ratio: 0.24035484949534544
  liftoff_velocity: 0.04127243483427194
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.3216e+09
  max_constraint_violation: 20.3449
  feasible: false
  evaluations: 1461
  seconds: 0.382361
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -0.017828
  constraint.eigenvalue: -0.457365
  constraint.phase_velocity: 20.3449
  constraint.torque_q31: -0.800647
  constraint.torque_q32: -0.754484
  constraint.torque_q41: 0.0058852
  constraint.torque_q42: -0.943095
  constraint.normal_force: -0.172929
  constraint.friction+: -0.318544
  constraint.friction-: 0.00166443
  constraint.torso: 0.00750914
  constraint.clearance: 1.23387e-05
  constraint.corner_current_back: -4.04318
  constraint.corner_target_near: -0.0104595
  constraint.clearance_mid: -5.41338
  constraint.swing_descent: -9.04004
  constraint.impact_friction+: -0.719854
  constraint.impact_friction-: -0.252455
  constraint.liftoff: -0.0414847
  constraint.speed_min: 0.999995
