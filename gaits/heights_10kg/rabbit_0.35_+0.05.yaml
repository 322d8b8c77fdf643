format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27649007902678735
  theta_minus: 0.17906247602101663
bezier:
  degree: 5
  coefficients:
    q31: [-0.86809385408153883, -0.83733002956468017, -0.41041975808097225, 0.23817792449529046, -0.19762541958093183, -0.20114376454328756]
    q32: [-0.20114376454328756, -0.40271055816922574, -0.52060646108767006, -1.2886704533542801, -1.4999970016858863, -0.86809385408153883]
    q41: [0.61422439787153782, 0.49728983756397349, 2.1389567496770895e-19, 3.0403720772390955e-15, 0, 0.19142932889064312]
    q42: [0.19142932889064312, 0.49943326112128389, 1.7999999999999996, 1.7999999999999228, 1.8, 0.61422439787153782]
properties:
  dtheta_plus: 0.62271358495218387
  step_length: 0.35000000000000003
  step_height: 0.050000000000000003
  step_duration: 1.0966618027855686
  speed: 0.31915035164987499
  max_abs_torque: 46.675042684460884
  min_normal_force_mg: 0.64544669605056582
  max_friction_ratio: 0.45675684445712034
  swing_clearance_mid: 0.21524572851557999
  cost_of_transport: 0.42311228979347754
  torque_cost: 1861.1623252837069
  zero_dynamics_eigenvalue: 0.55930536986783952
  impact_friction_ratio: 0.09417733597761023
  liftoff_velocity: 0.37085548647827765
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1861.16
  max_constraint_violation: 8.56913e-07
  feasible: true
  evaluations: 1637
  seconds: 0.52653
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.05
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
  constraint.periodicity: 8.56913e-07
  constraint.eigenvalue: -0.340695
  constraint.phase_velocity: -0.963669
  constraint.torque_q31: -0.903662
  constraint.torque_q32: -0.93544
  constraint.torque_q41: -0.912853
  constraint.torque_q42: -0.953503
  constraint.normal_force: -0.445447
  constraint.friction+: -0.0279115
  constraint.friction-: -0.440542
  constraint.clearance: 7.48538e-07
  constraint.corner_current_back: -4.01536
  constraint.corner_target_near: -0.825863
  constraint.clearance_mid: -3.30491
  constraint.swing_descent: -17.2153
  constraint.impact_friction+: -0.59156
  constraint.impact_friction-: -0.404035
  constraint.liftoff: -0.392804
