format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13108132552482787
  theta_minus: 0.64534601347856513
bezier:
  degree: 5
  coefficients:
    q31: [-0.087640301329518985, 0.14355590914461003, -0.062306445512067279, 0.31339044592842463, 0.29573215690086019, 0.35859190729400736]
    q32: [0.35859190729400736, 0.24318266114495665, -0.74934835330151117, -0.50887187639853781, -0.44831641815891249, -0.087640301329518985]
    q41: [0.11351201524913958, -0.11557426194583049, 1.6470754103336099e-17, 0.17309006978766114, 0.53886708217645252, 0.77390227600887285]
    q42: [0.77390227600887285, 1.1359934833026564, 1.8, 1.8, 1.2784009990945433, 0.11351201524913958]
properties:
  dtheta_plus: 0.99230905750503784
  step_length: 0.54999999999999993
  step_height: -0.20000000000000001
  step_duration: 0.64332007781696676
  speed: 0.85493989534161929
  max_abs_torque: 40.926631073951626
  min_normal_force_mg: 0.19923234711566692
  max_friction_ratio: 0.33996039240241982
  swing_clearance_mid: 0.23474375153416577
  cost_of_transport: 0.28308198622267439
  torque_cost: 234.75659215181466
  zero_dynamics_eigenvalue: 0.25423714923843449
  impact_friction_ratio: 0.19799416415399648
  liftoff_velocity: 0.71245775339792405
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 234.757
  max_constraint_violation: 1.54534e-06
  feasible: true
  evaluations: 649
  seconds: 0.105525
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: 5.15994e-07
  constraint.eigenvalue: -0.645763
  constraint.phase_velocity: -13.0926
  constraint.torque_q31: -0.993973
  constraint.torque_q32: -0.985068
  constraint.torque_q41: -0.990283
  constraint.torque_q42: -0.925556
  constraint.normal_force: 1.54534e-06
  constraint.friction+: -0.0747822
  constraint.friction-: -0.084282
  constraint.torso: -0.833005
  constraint.reach: -0.4
  constraint.clearance: 4.41961e-07
  constraint.corner_previous_front: -1.1537e-07
  constraint.corner_current_front: -3.99938
  constraint.clearance_mid: -3.69488
  constraint.swing_descent: -5.30916
  constraint.impact_friction+: -0.684702
  constraint.impact_friction-: -0.296255
  constraint.liftoff: -0.257305
  constraint.speed_min: -1.8498
