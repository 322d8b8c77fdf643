format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.3918801876829866
  theta_minus: 0.38140651362410111
bezier:
  degree: 5
  coefficients:
    q31: [-0.75823025288714607, -0.64553013724017205, -0.14490875942408349, -0.3225441519172248, -0.56182524761443731, -0.030069888853003685]
    q32: [-0.030069888853003685, 0.40806627808880913, 0.90182999353355786, -1.4825804986715265, -1.2584640806849972, -0.75823025288714607]
    q41: [0.16599505684752294, 0.35000165359831137, 9.8688126321953753e-17, 2.4004045516415936e-16, 0.68827176235011112, 0.24865173271402488]
    q42: [0.24865173271402488, -0.24332355873121594, 0, 1.6798735112159873, 0.85643756628847523, 0.16599505684752294]
properties:
  dtheta_plus: 1.6766583752381812
  step_length: 0.49500000000000011
  step_duration: 0.80710180116536256
  speed: 0.61330553256761022
  max_abs_torque: 46.089152833354483
  min_normal_force_mg: 0.86182115236925527
  max_friction_ratio: 0.39369144782714977
  swing_clearance_mid: 0.052160289413170691
  cost_of_transport: 0.20293186106035957
  torque_cost: 557.59767179866469
  zero_dynamics_eigenvalue: 0.66554207741671989
  impact_friction_ratio: 0.39370333874408486
  liftoff_velocity: 0.46358110791202689
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.17 m) (step 0.495 m, degree 5, started from the neighbouring load's rabbit_0.49.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 557.595
  max_constraint_violation: 3.7487e-06
  feasible: true
  evaluations: 513
  seconds: 0.167719
  nlopt_status: 3
  settings.step_length: 0.495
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
  constraint.periodicity: -3.7487e-06
  constraint.eigenvalue: -0.234458
  constraint.phase_velocity: -6.95008
  constraint.torque_q31: -0.90559
  constraint.torque_q32: -0.982817
  constraint.torque_q41: -0.976144
  constraint.torque_q42: -0.994753
  constraint.normal_force: -0.661819
  constraint.friction+: -0.177801
  constraint.friction-: -0.296875
  constraint.clearance: 2.2099e-07
  constraint.clearance_mid: -0.272202
  constraint.swing_descent: -1.76344
  constraint.impact_friction+: -0.924624
  constraint.impact_friction-: -0.191956
  constraint.liftoff: -0.182706
