format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18854969348690473
  theta_minus: 0.38888508341835426
bezier:
  degree: 5
  coefficients:
    q31: [-0.2077045178438616, 0.026751055940017254, 0.096938696675266514, 0.088645635244275808, 0.27498712360435684, 0.31193155417746277]
    q32: [0.31193155417746277, 0.21268945323653454, -0.23720493349868774, -0.84789354100050274, -0.55125974212260564, -0.2077045178438616]
    q41: [0.15693490435667407, -0.048547018175678386, 0, 1.2782838904810663e-17, 0.012995652993216178, 0.27253231412454332]
    q42: [0.27253231412454332, 0.68695289324268693, 1.8, 1.8, 1.0781214029757831, 0.15693490435667407]
properties:
  dtheta_plus: 1.0895190784380744
  step_length: 0.45000000000000007
  step_height: -0.050000000000000003
  step_duration: 0.63336281313815812
  speed: 0.71049324441761885
  max_abs_torque: 13.993702284766652
  min_normal_force_mg: 0.3099293701160159
  max_friction_ratio: 0.50002542987639775
  swing_clearance_mid: 0.21607871284821017
  cost_of_transport: 0.13054627406736682
  torque_cost: 65.742434754548697
  zero_dynamics_eigenvalue: 0.49891584767201919
  impact_friction_ratio: 0.3129309972264977
  liftoff_velocity: 0.67924794263500665
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 65.7425
  max_constraint_violation: 7.82887e-06
  feasible: true
  evaluations: 699
  seconds: 0.212765
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: 4.93545e-07
  constraint.eigenvalue: -0.401084
  constraint.phase_velocity: -10.2092
  constraint.torque_q31: -0.997239
  constraint.torque_q32: -0.997976
  constraint.torque_q41: -0.999286
  constraint.torque_q42: -0.991297
  constraint.normal_force: -0.10993
  constraint.friction+: 7.82887e-06
  constraint.friction-: -0.309938
  constraint.clearance: 8.2723e-07
  constraint.corner_previous_front: -0.505894
  constraint.corner_current_front: -3.11672
  constraint.clearance_mid: -3.32157
  constraint.swing_descent: -3.4138
  constraint.impact_friction+: -0.775831
  constraint.impact_friction-: -0.178532
  constraint.liftoff: -0.386669
