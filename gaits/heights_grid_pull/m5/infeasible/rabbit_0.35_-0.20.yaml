format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.082085299260703209
  theta_minus: 0.44552080938299526
bezier:
  degree: 5
  coefficients:
    q31: [0.25678415908674174, 0.25622476950583656, -0.5926918270485495, 0.33641624447932139, 0.58643112398387864, 0.2455202093829954]
    q32: [0.2455202093829954, -0.41574184671712339, 1.5, -0.19510632930250851, 0.13591662996132894, 0.25678415908674174]
    q41: [0.12226108330511014, -0.85556655903290313, 1.6083952313384859, 0.62599268123217411, 0.84131292969012184, 1.2000012]
    q42: [1.2000012, 1.4918621782452182, 1.2052289950832897, 1.7999998640290253, 0.82515961501313917, 0.12226108330511014]
properties:
  dtheta_plus: 0.32396457004960871
  step_length: 0.35000000000000003
  step_height: -0.20000000000000001
  step_duration: 0.79479594968835976
  speed: 0.44036459941351658
  max_abs_torque: 180.78331653458781
  min_normal_force_mg: 0.42418804081925049
  max_friction_ratio: 1.3213726526215439
  swing_clearance_mid: 0.29606584533193031
  cost_of_transport: 1.6699331935904749
  torque_cost: 30101.172892420214
  zero_dynamics_eigenvalue: 0.46198295479596219
  impact_friction_ratio: 0.029186081263049397
  liftoff_velocity: 0.34653867663856286
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.20.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 19934.7
  max_constraint_violation: 0.172244
  feasible: false
  evaluations: 1137
  seconds: 0.323856
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.2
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
  constraint.periodicity: 0.172244
  constraint.eigenvalue: -0.438017
  constraint.phase_velocity: 0.100188
  constraint.torque_q31: 0.00544267
  constraint.torque_q32: -0.634878
  constraint.torque_q41: -0.331854
  constraint.torque_q42: -0.956229
  constraint.normal_force: -0.568079
  constraint.friction+: 0.00425066
  constraint.friction-: 0.00108595
  constraint.torso: -0.170277
  constraint.contact_pull: 0.0396151
  constraint.reach: -0.4
  constraint.clearance: -8.43883e-06
  constraint.corner_previous_front: -1.79609
  constraint.corner_current_front: -0.00518552
  constraint.clearance_mid: -4.92132
  constraint.swing_descent: -10.622
  constraint.touchdown_forward: 0.0300353
  constraint.impact_friction+: -0.528961
  constraint.impact_friction-: -0.470614
  constraint.liftoff: -0.34481
  constraint.speed_min: 0.023029
