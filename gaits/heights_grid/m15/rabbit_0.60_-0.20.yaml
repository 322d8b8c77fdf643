format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13802352442595633
  theta_minus: 0.69235551085794178
bezier:
  degree: 5
  coefficients:
    q31: [-0.086037312819471773, 0.14129758738895914, 0.072413484173692741, 0.41414364797045039, 0.42227046993704853, 0.51878024544301338]
    q32: [0.51878024544301338, 0.42833115404555588, -0.37237449225893604, -0.45931844706320846, -0.43921771327043918, -0.086037312819471773]
    q41: [0.11828795425821231, -0.058527979856322215, 0, 0.044690776527681317, 0.37708179915759604, 0.56941090830103824]
    q42: [0.56941090830103824, 0.90891909238664659, 1.8, 1.8, 1.3194840822431364, 0.11828795425821231]
properties:
  dtheta_plus: 1.2128952207554091
  step_length: 0.59999999999999998
  step_height: -0.20000000000000001
  step_duration: 0.58687691358555771
  speed: 1.022360883706033
  max_abs_torque: 42.061141480348169
  min_normal_force_mg: 0.19658446150051342
  max_friction_ratio: 0.36684131872410081
  swing_clearance_mid: 0.2483289996179944
  cost_of_transport: 0.23591572006000042
  torque_cost: 184.59495258308576
  zero_dynamics_eigenvalue: 0.29096312390496432
  impact_friction_ratio: 0.23012207377134852
  liftoff_velocity: 0.7589923457546679
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 184.595
  max_constraint_violation: 9.53256e-06
  feasible: true
  evaluations: 562
  seconds: 0.260198
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.2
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
  constraint.periodicity: -9.53256e-06
  constraint.eigenvalue: -0.609037
  constraint.phase_velocity: -22.7459
  constraint.torque_q31: -0.99534
  constraint.torque_q32: -0.990107
  constraint.torque_q41: -0.986395
  constraint.torque_q42: -0.921371
  constraint.normal_force: 7.40097e-06
  constraint.friction+: -0.0558146
  constraint.friction-: -0.124414
  constraint.torso: -0.814783
  constraint.clearance: -3.58191e-07
  constraint.corner_previous_front: -0.0197057
  constraint.corner_current_front: -3.89483
  constraint.clearance_mid: -3.96658
  constraint.swing_descent: -4.78371
  constraint.impact_friction+: -0.711525
  constraint.impact_friction-: -0.263004
  constraint.liftoff: -0.264597
  constraint.speed_min: -2.40789
