format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29795223524782199
  theta_minus: 0.4755609596101551
bezier:
  degree: 5
  coefficients:
    q31: [-0.52630887706825402, -0.44595165307884577, -0.082130136253353442, 0.083272795912535072, 0.14372903954930041, 0.33237966288236914]
    q32: [0.33237966288236914, 0.25924182465415285, 0.27489325898066225, -0.79869609904859906, -0.88808381214242649, -0.52630887706825402]
    q41: [0.19331921568973498, 0.14748465394812094, 9.8540001435302657e-17, 1.6156264084281162e-16, 0, 0.02296852550444288]
    q42: [0.02296852550444288, 0.21230341292228699, 0.88113053163211996, 1.8, 1.2141126938244891, 0.19331921568973498]
properties:
  dtheta_plus: 1.0671396700625733
  step_length: 0.59999999999999998
  step_height: -0.050000000000000003
  step_duration: 0.91258050244543465
  speed: 0.65747624279960482
  max_abs_torque: 20.158814866378467
  min_normal_force_mg: 0.53687952533478955
  max_friction_ratio: 0.50001191142210655
  swing_clearance_mid: 0.16042439723990221
  cost_of_transport: 0.13275257285157357
  torque_cost: 202.44352042292846
  zero_dynamics_eigenvalue: 0.46078393058026296
  impact_friction_ratio: 0.44256566959169424
  liftoff_velocity: 0.56656232594539313
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 202.444
  max_constraint_violation: 6.40485e-06
  feasible: true
  evaluations: 647
  seconds: 0.154481
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.05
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
  constraint.periodicity: 8.82927e-07
  constraint.eigenvalue: -0.439216
  constraint.phase_velocity: -6.75438
  constraint.torque_q31: -0.982081
  constraint.torque_q32: -0.992686
  constraint.torque_q41: -0.999107
  constraint.torque_q42: -0.99115
  constraint.normal_force: -0.33688
  constraint.friction+: 6.40485e-06
  constraint.friction-: -0.310097
  constraint.torso: -0.727721
  constraint.clearance: 1.35727e-06
  constraint.corner_previous_front: -0.641999
  constraint.corner_current_front: -2.25113
  constraint.clearance_mid: -2.20849
  constraint.swing_descent: -2.17138
  constraint.impact_friction+: -0.861927
  constraint.impact_friction-: -0.0525207
  constraint.liftoff: -0.289753
  constraint.speed_min: -1.19158
