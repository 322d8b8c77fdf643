format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33995977447211517
  theta_minus: 0.50086518338985619
bezier:
  degree: 5
  coefficients:
    q31: [-0.60832324538777627, -0.69241716975210121, 0.08485533849074714, -0.026542243728958016, 0.071470255416851258, 0.30447212212868191]
    q32: [0.30447212212868191, 0.06409118900510577, 0.87501108972475439, -0.98681020691187726, -1.023139526978643, -0.60832324538777627]
    q41: [0.16332597772514623, 0.20929572253433026, 1.7640308159518059e-17, 0, 0, 0.019385158416172603]
    q42: [0.019385158416172603, 0.30076791405090653, 0.10846219482542836, 1.7999999999999998, 1.1885442154551467, 0.16332597772514623]
properties:
  dtheta_plus: 0.89784517012172937
  step_length: 0.64999999999999991
  step_height: -0.050000000000000003
  step_duration: 1.1658603100998481
  speed: 0.55752819987870739
  max_abs_torque: 37.960160339000808
  min_normal_force_mg: 0.55248332911653031
  max_friction_ratio: 0.50001818054682201
  swing_clearance_mid: 0.11614659213847728
  cost_of_transport: 0.15033422329365681
  torque_cost: 547.99061865050055
  zero_dynamics_eigenvalue: 0.41577957122458675
  impact_friction_ratio: 0.43699955110080663
  liftoff_velocity: 0.50203380757680316
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 547.984
  max_constraint_violation: 9.88676e-06
  feasible: true
  evaluations: 767
  seconds: 0.122112
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -7.05339e-06
  constraint.eigenvalue: -0.48422
  constraint.phase_velocity: -2.96144
  constraint.torque_q31: -0.936105
  constraint.torque_q32: -0.983204
  constraint.torque_q41: -0.998082
  constraint.torque_q42: -0.994128
  constraint.normal_force: -0.352481
  constraint.friction+: 9.88676e-06
  constraint.friction-: -0.404687
  constraint.torso: -0.596135
  constraint.clearance: -1.427e-05
  constraint.corner_previous_front: -0.633966
  constraint.corner_current_front: -1.5478
  constraint.clearance_mid: -1.32293
  constraint.swing_descent: -1.99616
  constraint.impact_friction+: -0.858597
  constraint.impact_friction-: -0.0577289
  constraint.liftoff: -0.242151
  constraint.speed_min: -0.858479
