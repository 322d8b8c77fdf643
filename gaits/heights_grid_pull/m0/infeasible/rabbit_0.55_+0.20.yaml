format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.57217804464004041
  theta_minus: 0.22238038759484577
bezier:
  degree: 5
  coefficients:
    q31: [-1.3297015734380528, -2.4528807482880297, -0.3064561951132263, -0.38471291994524803, 0.6463756401883376, -0.027633172461768829]
    q32: [-0.027633172461768829, -1.0746339342835218, 0.80336771318407663, -1.2334532466872474, -1.4797171780256235, -1.3297015734380528]
    q41: [1.0612592864130641, 1.3415208466736104, 1.3036326853549494e-10, 0.31926396790392558, 0, 0.046239348930268244]
    q42: [0.046239348930268244, 0.15627213539185192, 1.8, 1.8, 1.8, 1.0612592864130641]
properties:
  dtheta_plus: 0
  step_length: 0.55000000000000004
  step_height: 0.20000000000000001
  step_duration: 794558.4322348875
  speed: 6.9220837346473342e-07
  max_abs_torque: 43.034479802468745
  min_normal_force_mg: 0.62324326847145939
  max_friction_ratio: 0.45508046553210263
  swing_clearance_mid: 0.21759670943926776
  cost_of_transport: 0.63785068360068387
  torque_cost: 2300597904.4717002
  zero_dynamics_eigenvalue: 0.40861153355683605
  impact_friction_ratio: 0.061732080042142853
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6.36406e+07
  max_constraint_violation: 2.20816
  feasible: false
  evaluations: 1505
  seconds: 0.418193
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
  settings.step_height: 0.2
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
  constraint.periodicity: -0.737203
  constraint.eigenvalue: -0.491388
  constraint.phase_velocity: 2.20816
  constraint.torque_q31: -0.19073
  constraint.torque_q32: -0.770726
  constraint.torque_q41: -0.696939
  constraint.torque_q42: -0.977217
  constraint.normal_force: -0.274397
  constraint.friction+: 0.00185328
  constraint.friction-: 0.0290602
  constraint.torso: 0.0836197
  constraint.contact_pull: 1.19341
  constraint.reach: -0.164629
  constraint.clearance: 0.191451
  constraint.corner_current_back: -4.43905
  constraint.corner_target_near: -1.99318
  constraint.clearance_mid: -3.35193
  constraint.swing_descent: -22.5834
  constraint.touchdown_forward: -8.66323
  constraint.impact_friction+: -0.437435
  constraint.impact_friction-: -0.560665
  constraint.liftoff: -0.186374
  constraint.speed_min: 0.999981
