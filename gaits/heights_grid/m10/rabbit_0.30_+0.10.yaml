format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27035722821509445
  theta_minus: 0.15081895762520264
bezier:
  degree: 5
  coefficients:
    q31: [-1.1754130902932109, -1.8363645030699352, -0.58543851991549234, -0.24024559559168621, -0.066368774166972733, -0.48358678140676914]
    q32: [-0.48358678140676914, -1.3446684650334175, 0.64729946874903443, -1.5, -1.5, -1.1754130902932109]
    q41: [1.0675509538281049, 1.5310522747543938, 0, 0.039768742398400322, 1.0000000000001905e-06, 0.52625070773581528]
    q42: [0.52625070773581528, 1.4517591238035319, 1.8, 1.5098275699569621, 1.8, 1.0675509538281049]
properties:
  dtheta_plus: 0.27003637944237346
  step_length: 0.30000000000000004
  step_height: 0.10000000000000001
  step_duration: 0.99999631644176101
  speed: 0.30000110507154232
  max_abs_torque: 96.003281599123341
  min_normal_force_mg: 0.65972446145433761
  max_friction_ratio: 0.214928165100739
  swing_clearance_mid: 0.28086139275480765
  cost_of_transport: 1.2228544471031095
  torque_cost: 12659.64030113592
  zero_dynamics_eigenvalue: 0.41936147633766618
  impact_friction_ratio: 0.20205705219961367
  liftoff_velocity: 0.10626232986625669
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, height 0.1 m, degree 5, started from rabbit_0.30_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 12659.5
  max_constraint_violation: 8.47927e-06
  feasible: true
  evaluations: 2907
  seconds: 0.485167
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.1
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
  constraint.periodicity: 3.8122e-06
  constraint.eigenvalue: -0.480639
  constraint.phase_velocity: -0.822979
  constraint.torque_q31: -0.789061
  constraint.torque_q32: -0.955689
  constraint.torque_q41: -0.590411
  constraint.torque_q42: -0.992027
  constraint.normal_force: -0.459726
  constraint.friction+: -0.332032
  constraint.friction-: -0.327694
  constraint.torso: -0.00929863
  constraint.reach: -0.303951
  constraint.clearance: 1.10132e-07
  constraint.corner_current_back: -4.3921
  constraint.corner_target_near: -1.83061
  constraint.clearance_mid: -4.61723
  constraint.swing_descent: -27.935
  constraint.impact_friction+: -0.292041
  constraint.impact_friction-: -0.68815
  constraint.liftoff: -0.21331
  constraint.speed_min: 8.47927e-06
