format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19662649706853233
  theta_minus: 0.34203103611338137
bezier:
  degree: 5
  coefficients:
    q31: [-0.099869566931340276, -0.13032592389425524, -0.037693806826613725, 0.16881471106560428, 0.074387792428364435, 0.016302286305574565]
    q32: [0.016302286305574565, -0.19123913914718046, -0.93420431174219232, -0.74362226361734496, -0.17385862093458088, -0.099869566931340276]
    q41: [0.018199246078878371, -0.028465178757865459, 5.2092526256139471e-20, 0.23281858241290065, 0.61276183779549287, 0.86317060596887618]
    q42: [0.86317060596887618, 1.1331925832576413, 1.6817738750837166, 0.91157171151088878, 2.171183671829187e-20, 0.018199246078878371]
properties:
  dtheta_plus: 0.5400614792482521
  step_length: 0.39999999999999997
  step_height: -0.10000000000000001
  step_duration: 1.2940894486986427
  speed: 0.30909764421790659
  max_abs_torque: 68.88613783789647
  min_normal_force_mg: 1.1839767801493719
  max_friction_ratio: 0.32976709053783232
  swing_clearance_mid: 0.1008893354243795
  cost_of_transport: 0.39334048414352651
  torque_cost: 3079.7366940840202
  zero_dynamics_eigenvalue: 0.4920844549585941
  impact_friction_ratio: 0.15794548451611484
  liftoff_velocity: 0.40733718701006527
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3079.74
  max_constraint_violation: 4.58356e-06
  feasible: true
  evaluations: 1972
  seconds: 0.319578
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.1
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
  constraint.periodicity: 2.36625e-06
  constraint.eigenvalue: -0.407916
  constraint.phase_velocity: -9.5186e-07
  constraint.torque_q31: -0.932986
  constraint.torque_q32: -0.962883
  constraint.torque_q41: -0.789139
  constraint.torque_q42: -0.99698
  constraint.normal_force: -0.983977
  constraint.friction+: -0.216285
  constraint.friction-: -0.614384
  constraint.torso: -0.791823
  constraint.contact_pull: 1.20161e-06
  constraint.reach: -0.102973
  constraint.clearance: 8.25823e-07
  constraint.corner_previous_front: 4.58356e-06
  constraint.corner_current_front: -2.13203
  constraint.clearance_mid: -1.01779
  constraint.swing_descent: -6.88961
  constraint.touchdown_forward: -3.46866
  constraint.impact_friction+: -0.649889
  constraint.impact_friction-: -0.337866
  constraint.liftoff: -0.342126
  constraint.speed_min: -0.0303087
