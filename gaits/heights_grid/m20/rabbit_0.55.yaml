format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33919706295562779
  theta_minus: 0.36622487762006289
bezier:
  degree: 5
  coefficients:
    q31: [-0.71350064868787366, -0.75219359596914792, -0.13460759684446358, 0.13948350413797714, -0.077559238098222016, 0.12385524901774198]
    q32: [0.12385524901774198, -0.0026488591765010394, 0.29015429175752422, -0.39871574225324674, -1.2158485995115997, -0.71350064868787366]
    q41: [0.28225905286176911, 0.32790934353851775, 5.3341899853339564e-19, 0, 5.5751708588278048e-18, 0.018391138601919214]
    q42: [0.018391138601919214, 0.1937494860307073, 0.99867653349985919, 1.0629460515948377, 1.4504171526023832, 0.28225905286176911]
properties:
  dtheta_plus: 0.85442209236355193
  step_length: 0.55000000000000016
  step_duration: 1.222103155091059
  speed: 0.45004384262392283
  max_abs_torque: 52.479428329454194
  min_normal_force_mg: 0.62566818493343868
  max_friction_ratio: 0.49999864945888289
  swing_clearance_mid: 0.12272848728613261
  cost_of_transport: 0.21175595771122235
  torque_cost: 966.1848944144798
  zero_dynamics_eigenvalue: 0.5323407661298305
  impact_friction_ratio: 0.40671453142003533
  liftoff_velocity: 0.41908339438413222
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 966.18
  max_constraint_violation: 3.29762e-06
  feasible: true
  evaluations: 1684
  seconds: 0.308156
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -3.29762e-06
  constraint.eigenvalue: -0.367659
  constraint.phase_velocity: -1.50277
  constraint.torque_q31: -0.908312
  constraint.torque_q32: -0.877595
  constraint.torque_q41: -0.993305
  constraint.torque_q42: -0.957617
  constraint.normal_force: -0.425665
  constraint.friction+: -2.55877e-07
  constraint.friction-: -0.457073
  constraint.torso: -0.549032
  constraint.reach: -0.4
  constraint.clearance: -0.116958
  constraint.clearance_mid: -1.45457
  constraint.swing_descent: -3.4369
  constraint.impact_friction+: -0.839905
  constraint.impact_friction-: -0.0864119
  constraint.liftoff: -0.254559
  constraint.speed_min: -0.500177
