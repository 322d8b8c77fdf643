format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29237645707466636
  theta_minus: 0.47844073745513549
bezier:
  degree: 5
  coefficients:
    q31: [-0.1856102210225497, -0.65759390016814678, -0.068958055114832523, 1.0187137850324055, 0.20409127201720634, 0.080649552304480496]
    q32: [0.080649552304480496, -0.38376342319364687, -0.71853851826726101, 0.30575129731228518, -0.089214730426291342, -0.1856102210225497]
    q41: [0.03289210555611901, 0.10331831921820978, 0, 0.27870285774468145, 0.90175429544279118, 1.0420069479616623]
    q42: [1.0420069479616623, 1.0439523934829176, 1.8, 0.59805979949653432, 0, 0.03289210555611901]
properties:
  dtheta_plus: 0.62636340347378916
  step_length: 0.55000000000000004
  step_height: -0.14999999999999999
  step_duration: 1.4382896396146405
  speed: 0.38239863852969208
  max_abs_torque: 62.085972316626552
  min_normal_force_mg: 0.81524234670419926
  max_friction_ratio: 0.49999998105281573
  swing_clearance_mid: 0.076727914542704945
  cost_of_transport: 0.35291986496368349
  torque_cost: 2753.1995457960679
  zero_dynamics_eigenvalue: 0.52194083826128546
  impact_friction_ratio: 0.24735201195784365
  liftoff_velocity: 0.30947960443961209
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2753.19
  max_constraint_violation: 5.36008e-06
  feasible: true
  evaluations: 495
  seconds: 0.130289
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.15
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
  constraint.periodicity: -3.04665e-06
  constraint.eigenvalue: -0.378059
  constraint.phase_velocity: -0.613011
  constraint.torque_q31: -0.923559
  constraint.torque_q32: -0.995554
  constraint.torque_q41: -0.828729
  constraint.torque_q42: -0.995513
  constraint.normal_force: -0.615635
  constraint.friction+: 3.45455e-07
  constraint.friction-: -0.359916
  constraint.torso: -0.299973
  constraint.contact_pull: 5.36008e-06
  constraint.reach: -0.373722
  constraint.clearance: -8.59951e-11
  constraint.corner_previous_front: -2.26299e-08
  constraint.corner_current_front: -1.41996
  constraint.clearance_mid: -0.534558
  constraint.swing_descent: -5.69621
  constraint.touchdown_forward: -1.0147
  constraint.impact_friction+: -0.725488
  constraint.impact_friction-: -0.245257
  constraint.liftoff: -0.200811
  constraint.speed_min: -0.274755
