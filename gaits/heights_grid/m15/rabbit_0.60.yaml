format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37306148311801796
  theta_minus: 0.40014524764866638
bezier:
  degree: 5
  coefficients:
    q31: [-0.8496849728722301, -1.0331045508910075, -0.25718057993436799, 0.1582554875304571, -0.1306342208687794, 0.064044821138624808]
    q32: [0.064044821138624808, -0.13242029833698085, 0.17241808948183504, -0.32402747931333742, -1.2999791750094001, -0.8496849728722301]
    q41: [0.29687626840393017, 0.51132058684854131, 2.3955150539535681e-21, 1.0932018975500814e-20, 0, 0.015830141915589117]
    q42: [0.015830141915589117, 0.21081917133108885, 0.92073777567597215, 1.0212428266023852, 1.3837334252582842, 0.29687626840393017]
properties:
  dtheta_plus: 0.86978632082038088
  step_length: 0.6000000000000002
  step_duration: 1.1962961015355098
  speed: 0.50154806926969686
  max_abs_torque: 64.32731525613454
  min_normal_force_mg: 0.50527908196393767
  max_friction_ratio: 0.49999998231588144
  swing_clearance_mid: 0.11525968895289779
  cost_of_transport: 0.20573053633991176
  torque_cost: 1182.406779015447
  zero_dynamics_eigenvalue: 0.48147270483513027
  impact_friction_ratio: 0.43920391422362065
  liftoff_velocity: 0.41870835224863184
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1182.4
  max_constraint_violation: 2.4461e-06
  feasible: true
  evaluations: 2210
  seconds: 0.344939
  nlopt_status: 3
  settings.step_length: 0.6
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -2.4461e-06
  constraint.eigenvalue: -0.418527
  constraint.phase_velocity: -2.57754
  constraint.torque_q31: -0.877562
  constraint.torque_q32: -0.816088
  constraint.torque_q41: -0.99519
  constraint.torque_q42: -0.982272
  constraint.normal_force: -0.305278
  constraint.friction+: 1.64246e-07
  constraint.friction-: -0.406449
  constraint.torso: -0.345385
  constraint.reach: -0.4
  constraint.clearance: -0.114699
  constraint.clearance_mid: -1.30519
  constraint.swing_descent: -3.36012
  constraint.impact_friction+: -0.85992
  constraint.impact_friction-: -0.0556639
  constraint.liftoff: -0.240251
  constraint.speed_min: -0.671849
