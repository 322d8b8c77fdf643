format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14212715192397474
  theta_minus: 0.309950119061702
bezier:
  degree: 5
  coefficients:
    q31: [-0.164362388443095, 0.050557868888935015, 0.085463950015824616, 0.056095587509736526, 0.14100666352288166, 0.1185569744128171]
    q32: [0.1185569744128171, -0.0010480846371931918, -0.39812908349803783, -0.86193985330197387, -0.45258217491917813, -0.164362388443095]
    q41: [0.14320161759543767, -0.068650287230368451, 5.8354217318716886e-18, 1.2412632567301331e-17, 0.17826299840490611, 0.48151743385496698]
    q42: [0.48151743385496698, 0.90342389997981587, 1.8, 1.8, 0.90585586462764722, 0.14320161759543767]
properties:
  dtheta_plus: 0.87888976559831355
  step_length: 0.34999999999999998
  step_height: -0.050000000000000003
  step_duration: 0.58907631126487414
  speed: 0.59415052567378634
  max_abs_torque: 14.079271972475372
  min_normal_force_mg: 0.19999845338819425
  max_friction_ratio: 0.4274844876576625
  swing_clearance_mid: 0.20963809527854987
  cost_of_transport: 0.13981914512118376
  torque_cost: 62.261351499258247
  zero_dynamics_eigenvalue: 0.47526004886948708
  impact_friction_ratio: 0.23609884414517501
  liftoff_velocity: 0.6978123822455623
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:26Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 62.2611
  max_constraint_violation: 5.37528e-06
  feasible: true
  evaluations: 884
  seconds: 0.286112
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -5.2858e-06
  constraint.eigenvalue: -0.42474
  constraint.phase_velocity: -7.00715
  constraint.torque_q31: -0.999399
  constraint.torque_q32: -0.99119
  constraint.torque_q41: -0.998976
  constraint.torque_q42: -0.996574
  constraint.normal_force: 5.37528e-06
  constraint.friction+: -0.0145022
  constraint.friction-: -0.185492
  constraint.clearance: -1.44041e-08
  constraint.corner_previous_front: -0.53157
  constraint.corner_current_front: -2.88169
  constraint.clearance_mid: -3.19276
  constraint.swing_descent: -5.15709
  constraint.impact_friction+: -0.716403
  constraint.impact_friction-: -0.25684
  constraint.liftoff: -0.466683
