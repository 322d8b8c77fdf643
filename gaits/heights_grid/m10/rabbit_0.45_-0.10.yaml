format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14890335202962968
  theta_minus: 0.44822960837532477
bezier:
  degree: 5
  coefficients:
    q31: [-0.15136526249802562, 0.066510802287527981, 0.078962241092709412, 0.16583593256540657, 0.19540454360551107, 0.21370700897520378]
    q32: [0.21370700897520378, 0.097984810552234403, -0.39192710732985037, -0.77292048198631269, -0.45430006200442052, -0.15136526249802562]
    q41: [0.12897204182260319, -0.059539300739693157, 1.7498946301555197e-16, 0, 0.31402691464235793, 0.59309341968605345]
    q42: [0.59309341968605345, 1.0113319754648107, 1.8, 1.8, 0.99514426084092622, 0.12897204182260319]
properties:
  dtheta_plus: 0.99043455005102476
  step_length: 0.45000000000000007
  step_height: -0.10000000000000001
  step_duration: 0.60787372219783276
  speed: 0.74028533158659449
  max_abs_torque: 16.017587644531641
  min_normal_force_mg: 0.19049751485576721
  max_friction_ratio: 0.35441707339018569
  swing_clearance_mid: 0.22357369228670138
  cost_of_transport: 0.16069418316187101
  torque_cost: 83.85313979780021
  zero_dynamics_eigenvalue: 0.36249696149660365
  impact_friction_ratio: 0.2382783334064088
  liftoff_velocity: 0.76782319742493355
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 83.8528
  max_constraint_violation: 7.20171e-06
  feasible: true
  evaluations: 612
  seconds: 0.145992
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.1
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
  constraint.periodicity: -5.72051e-06
  constraint.eigenvalue: -0.537503
  constraint.phase_velocity: -11.4537
  constraint.torque_q31: -0.998247
  constraint.torque_q32: -0.992043
  constraint.torque_q41: -0.996404
  constraint.torque_q42: -0.988597
  constraint.normal_force: 7.20171e-06
  constraint.friction+: -0.0430296
  constraint.friction-: -0.153775
  constraint.torso: -0.896626
  constraint.clearance: -3.49421e-07
  constraint.corner_previous_front: -0.240402
  constraint.corner_current_front: -3.29993
  constraint.clearance_mid: -3.47147
  constraint.swing_descent: -4.95436
  constraint.impact_friction+: -0.718172
  constraint.impact_friction-: -0.254594
  constraint.liftoff: -0.376376
  constraint.speed_min: -1.46763
