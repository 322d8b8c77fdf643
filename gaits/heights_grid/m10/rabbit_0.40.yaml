format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23768619701978111
  theta_minus: 0.26989771729178236
bezier:
  degree: 5
  coefficients:
    q31: [-0.45141464163286549, -0.26389417333379062, -0.10185419275565101, 0.071987068599295601, 0.028626886895912675, 0.1645872445889415]
    q32: [0.1645872445889415, 0.2018034254640016, 0.23359847979142867, -0.75807653105966588, -0.83012576252152737, -0.45141464163286549]
    q41: [0.26210623722366144, 0.098938982107929424, 1.8321746165584143e-17, 1.9884627832386734e-17, 2.639778180118027e-17, 0.045270293403174434]
    q42: [0.045270293403174434, 0.15101060914116612, 0.34443077928471072, 1.8, 1.1509676393133494, 0.26210623722366144]
properties:
  dtheta_plus: 0.92374113453190765
  step_length: 0.40000000000000008
  step_duration: 0.90265856917918519
  speed: 0.44313543753728746
  max_abs_torque: 20.029690851294038
  min_normal_force_mg: 0.89825632486318019
  max_friction_ratio: 0.3645391052447659
  swing_clearance_mid: 0.095484843238177131
  cost_of_transport: 0.14366026627961778
  torque_cost: 193.84111951132257
  zero_dynamics_eigenvalue: 0.67492234572142829
  impact_friction_ratio: 0.36260332676803969
  liftoff_velocity: 0.4225611578921894
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 193.84
  max_constraint_violation: 2.95097e-06
  feasible: true
  evaluations: 735
  seconds: 0.111772
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.95097e-06
  constraint.eigenvalue: -0.225078
  constraint.phase_velocity: -2.35783
  constraint.torque_q31: -0.982169
  constraint.torque_q32: -0.986158
  constraint.torque_q41: -0.994742
  constraint.torque_q42: -0.993267
  constraint.normal_force: -0.698255
  constraint.friction+: -0.121678
  constraint.friction-: -0.340231
  constraint.torso: -0.842353
  constraint.reach: -0.4
  constraint.clearance: -4.02123e-07
  constraint.clearance_mid: -0.909697
  constraint.swing_descent: -3.36055
  constraint.impact_friction+: -0.810938
  constraint.impact_friction-: -0.129167
  constraint.liftoff: -0.329983
  constraint.speed_min: -0.477139
