format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.21951995977238611
  theta_minus: 0.30061149291100125
bezier:
  degree: 5
  coefficients:
    q31: [-0.23892638725501056, -0.048695421566367053, -0.089619809978971302, 0.22071854629812976, -0.053637573130251498, 0.038974954344082574]
    q32: [0.038974954344082574, 0.098463733332616737, -0.33859985831586753, -1.018986952392513, -0.53152540546250193, -0.23892638725501056]
    q41: [0.12104024453235732, 0.0052318177895259166, 5.2942100302235534e-17, 0, 0.47481791707070048, 0.60550046670094593]
    q42: [0.60550046670094593, 0.71570993933917715, 1.0018013581758114, 1.7310403839616493, 0.41159233881041746, 0.12104024453235732]
properties:
  dtheta_plus: 0.87363086300803006
  step_length: 0.39999999999999991
  step_height: -0.050000000000000003
  step_duration: 1.2267375761109025
  speed: 0.32606810762910726
  max_abs_torque: 41.784468082025256
  min_normal_force_mg: 0.97187733633348161
  max_friction_ratio: 0.4132214549553434
  swing_clearance_mid: 0.10670386079931704
  cost_of_transport: 0.2369724955271019
  torque_cost: 1084.5249352649034
  zero_dynamics_eigenvalue: 0.5535773744431024
  impact_friction_ratio: 0.15897786159146579
  liftoff_velocity: 0.44417453068131463
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1084.52
  max_constraint_violation: 3.52778e-06
  feasible: true
  evaluations: 970
  seconds: 0.265683
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -2.02372e-06
  constraint.eigenvalue: -0.346423
  constraint.phase_velocity: -0.0122775
  constraint.torque_q31: -0.923106
  constraint.torque_q32: -0.978587
  constraint.torque_q41: -0.922403
  constraint.torque_q42: -0.988311
  constraint.normal_force: -0.771877
  constraint.friction+: -0.103068
  constraint.friction-: -0.385542
  constraint.torso: -0.926194
  constraint.contact_pull: 3.52778e-06
  constraint.reach: -0.4
  constraint.clearance: 1.62708e-09
  constraint.corner_previous_front: 5.27191e-09
  constraint.corner_current_front: -1.73185
  constraint.clearance_mid: -1.13408
  constraint.swing_descent: -4.91281
  constraint.touchdown_forward: 1.39764e-08
  constraint.impact_friction+: -0.650805
  constraint.impact_friction-: -0.336793
  constraint.liftoff: -0.325399
  constraint.speed_min: -0.0869104
