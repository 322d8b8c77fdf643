format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33553861213259151
  theta_minus: 0.3709939243132408
bezier:
  degree: 5
  coefficients:
    q31: [-0.76155558337617113, -0.78963460373193761, -0.23398248823207249, 0.2303161949062115, -0.06479029919373136, 0.095610754387045638]
    q32: [0.095610754387045638, -0.037061051673099393, -0.055518141294021738, -0.26217391762885034, -1.2203851557550511, -0.76155558337617113]
    q41: [0.32347318534459951, 0.32979557128528908, 2.541098841762901e-21, 2.1175823681357508e-21, 6.7762635780344027e-21, 0.022205582709830564]
    q42: [0.022205582709830564, 0.184930480804185, 1.6658039747439028, 1.1275579764030539, 1.5383082885809309, 0.32347318534459951]
properties:
  dtheta_plus: 0.88416252077341351
  step_length: 0.55000000000000004
  step_duration: 1.1677007456806141
  speed: 0.4710110891291957
  max_abs_torque: 47.862007103159009
  min_normal_force_mg: 0.5435161985493292
  max_friction_ratio: 0.49999998299151249
  swing_clearance_mid: 0.18223658459227668
  cost_of_transport: 0.1950948319068552
  torque_cost: 678.66547482828298
  zero_dynamics_eigenvalue: 0.51760210073775992
  impact_friction_ratio: 0.43281858085001546
  liftoff_velocity: 0.44020624879528958
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 678.663
  max_constraint_violation: 2.27594e-06
  feasible: true
  evaluations: 2128
  seconds: 0.522515
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -2.27594e-06
  constraint.eigenvalue: -0.382398
  constraint.phase_velocity: -2.18352
  constraint.torque_q31: -0.940306
  constraint.torque_q32: -0.898187
  constraint.torque_q41: -0.994929
  constraint.torque_q42: -0.95961
  constraint.normal_force: -0.343515
  constraint.friction+: 2.55392e-07
  constraint.friction-: -0.369466
  constraint.torso: -0.482474
  constraint.clearance: -0.136698
  constraint.clearance_mid: -2.64473
  constraint.swing_descent: -3.84613
  constraint.impact_friction+: -0.856074
  constraint.impact_friction-: -0.0616543
  constraint.liftoff: -0.27893
  constraint.speed_min: -0.570058
