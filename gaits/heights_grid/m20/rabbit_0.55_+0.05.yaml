format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40844080672451738
  theta_minus: 0.30696291653727292
bezier:
  degree: 5
  coefficients:
    q31: [-1.0922644078663257, -1.3580175140766011, -0.50080516342910253, 0.41406175533153267, -0.27370795025350864, -0.15425275153575047]
    q32: [-0.15425275153575047, -0.30200296423664907, 0.022353599984654311, -0.4804130740716247, -1.5, -1.0922644078663257]
    q41: [0.48819480666171866, 0.88082644217181816, 0, 1.7390364282428539e-19, 3.7724825721811997e-16, 0.042978940524148759]
    q42: [0.042978940524148759, 0.19661993387173421, 1.8, 1.2731787549225551, 1.2461411055790439, 0.48819480666171866]
properties:
  dtheta_plus: 0.83771927659942347
  step_length: 0.54999999999999993
  step_height: 0.050000000000000003
  step_duration: 1.3609322901228167
  speed: 0.40413472734221439
  max_abs_torque: 79.553694062375371
  min_normal_force_mg: 0.98994396544809171
  max_friction_ratio: 0.49999999601121936
  swing_clearance_mid: 0.17261783653896071
  cost_of_transport: 0.35373825806052389
  torque_cost: 3232.2261233950685
  zero_dynamics_eigenvalue: 0.52456434455783596
  impact_friction_ratio: 0.30545306231872954
  liftoff_velocity: 0.26205374321584907
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3232.22
  max_constraint_violation: 2.18109e-06
  feasible: true
  evaluations: 529
  seconds: 0.0835153
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.05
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
  constraint.periodicity: -2.18109e-06
  constraint.eigenvalue: -0.375436
  constraint.phase_velocity: -0.760268
  constraint.torque_q31: -0.719218
  constraint.torque_q32: -0.841342
  constraint.torque_q41: -0.928938
  constraint.torque_q42: -0.984651
  constraint.normal_force: -0.789943
  constraint.friction+: 5.3504e-07
  constraint.friction-: -0.354104
  constraint.torso: -0.168268
  constraint.reach: -0.4
  constraint.clearance: -1.46328e-08
  constraint.corner_current_back: -2.5444
  constraint.corner_target_near: 3.28802e-09
  constraint.clearance_mid: -2.45236
  constraint.swing_descent: -6.807
  constraint.impact_friction+: -0.770318
  constraint.impact_friction-: -0.186061
  constraint.liftoff: -0.18855
  constraint.speed_min: -0.347145
