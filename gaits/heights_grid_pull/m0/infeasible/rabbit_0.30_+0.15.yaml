format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43107840288282506
  theta_minus: 0.014251308001091784
bezier:
  degree: 5
  coefficients:
    q31: [-1.2859281692150635, -2.3239378758714047, -0.055943021888143325, -0.73705220558863327, 0.22100973756265974, -0.54725858018911977]
    q32: [-0.54725858018911977, -1.8056521636324958, 0.40066426918212039, -1.4996386978388898, -1.4999999999997711, -1.2859281692150635]
    q41: [1.0541899264622769, 1.2659366349903363, 0, 0.36387242140017478, 0, 0.46751017017822327]
    q42: [0.46751017017822327, 1.122272141342775, 1.8, 1.8, 1.7999999999996279, 1.0541899264622769]
properties:
  dtheta_plus: 0
  step_length: 0.30000000000000004
  step_height: 0.14999999999999999
  step_duration: 445329.7108839156
  speed: 6.7365817430986827e-07
  max_abs_torque: 77.883128259799207
  min_normal_force_mg: 0.16977723172905701
  max_friction_ratio: 1.4435153094177038
  swing_clearance_mid: 0.22677860651185144
  cost_of_transport: 1.101985001741123
  torque_cost: 3270706542.8612185
  zero_dynamics_eigenvalue: 0.48324029818572717
  impact_friction_ratio: 0.19312528327441825
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, height 0.15 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.85486e+09
  max_constraint_violation: 105.525
  feasible: false
  evaluations: 752
  seconds: 0.19548
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
  settings.step_height: 0.15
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
  constraint.periodicity: -1.11541
  constraint.eigenvalue: -0.41676
  constraint.phase_velocity: 105.525
  constraint.torque_q31: -0.731369
  constraint.torque_q32: -0.926842
  constraint.torque_q41: -0.898833
  constraint.torque_q42: -0.994623
  constraint.normal_force: 0.0127962
  constraint.friction+: -0.265772
  constraint.friction-: 0.176583
  constraint.torso: 0.0916537
  constraint.contact_pull: -0.187204
  constraint.reach: 1.21481e-11
  constraint.clearance: 0.110593
  constraint.corner_current_back: -4.75584
  constraint.corner_target_near: -2.174
  constraint.clearance_mid: -3.53557
  constraint.swing_descent: -34.3564
  constraint.touchdown_forward: -18.025
  constraint.impact_friction+: -0.301307
  constraint.impact_friction-: -0.68055
  constraint.liftoff: -0.357353
  constraint.speed_min: 0.999997
