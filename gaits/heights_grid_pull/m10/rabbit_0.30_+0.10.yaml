format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26574112781615777
  theta_minus: 0.15289565515827713
bezier:
  degree: 5
  coefficients:
    q31: [-1.1405079555822102, -1.8241013036280329, -0.50033413641363711, -0.33067975845186004, 0.036067028839361262, -0.43803994975980376]
    q32: [-0.43803994975980376, -1.3197350135996087, 0.96738008599315484, -1.5, -1.5, -1.1405079555822102]
    q41: [1.0517626164195104, 1.3891158967620869, 1.4258952634078892e-17, 0.049967588781692572, 1.9999999999999999e-06, 0.48410017072356737]
    q42: [0.48410017072356737, 1.2510031553244754, 1.8, 1.8, 1.8, 1.0517626164195104]
properties:
  dtheta_plus: 0.26149753560163802
  step_length: 0.29999999999999999
  step_height: 0.10000000000000001
  step_duration: 0.99999601897835089
  speed: 0.30000119431124928
  max_abs_torque: 91.726958620579722
  min_normal_force_mg: 0.85150789824010453
  max_friction_ratio: 0.21597350068599305
  swing_clearance_mid: 0.33091882046478466
  cost_of_transport: 1.2695376279207384
  torque_cost: 12678.124098901431
  zero_dynamics_eigenvalue: 0.47298995232629126
  impact_friction_ratio: 0.2782315910066257
  liftoff_velocity: 0.10744384019345576
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 12678
  max_constraint_violation: 3.15677e-06
  feasible: true
  evaluations: 680
  seconds: 0.172117
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.1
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
  constraint.periodicity: 1.90278e-06
  constraint.eigenvalue: -0.42701
  constraint.phase_velocity: -0.709518
  constraint.torque_q31: -0.786902
  constraint.torque_q32: -0.952004
  constraint.torque_q41: -0.626053
  constraint.torque_q42: -0.991164
  constraint.normal_force: -0.651508
  constraint.friction+: -0.341024
  constraint.friction-: -0.401542
  constraint.torso: -1.20527e-08
  constraint.contact_pull: -1.21186e-05
  constraint.reach: -0.124964
  constraint.clearance: 7.73612e-07
  constraint.corner_current_back: -4.87603
  constraint.corner_target_near: -2.01082
  constraint.clearance_mid: -5.61838
  constraint.swing_descent: -29.5116
  constraint.touchdown_forward: -12.4691
  constraint.impact_friction+: -0.213653
  constraint.impact_friction-: -0.749752
  constraint.liftoff: -0.246139
  constraint.speed_min: 3.15677e-06
