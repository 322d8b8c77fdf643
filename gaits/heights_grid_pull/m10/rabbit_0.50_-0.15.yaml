format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25258215398399797
  theta_minus: 0.44921991137244255
bezier:
  degree: 5
  coefficients:
    q31: [-0.22175396648965984, -0.21880312732598597, -0.15556964313307375, 0.63823900632161656, -0.0055712505632951551, 0.014459775663454591]
    q32: [0.014459775663454591, -0.12921429771797976, -0.64780520719145118, -0.39417583132886247, -0.48290768398618089, -0.22175396648965984]
    q41: [0.12090425172340356, -0.10500693656312825, 0, 0.28698315097856447, 0.90988187208107596, 1.0520808981300558]
    q42: [1.0520808981300558, 1.0746668679695519, 1.5234660984004076, 1.2873590300383007, 0.54092957612277592, 0.12090425172340356]
properties:
  dtheta_plus: 0.67399105148456417
  step_length: 0.5
  step_height: -0.14999999999999999
  step_duration: 1.4806287251476107
  speed: 0.33769438043973699
  max_abs_torque: 78.436189338110069
  min_normal_force_mg: 0.98283467461734009
  max_friction_ratio: 0.49999830289361519
  swing_clearance_mid: 0.12241345790791869
  cost_of_transport: 0.40930628542258479
  torque_cost: 3517.3512698492682
  zero_dynamics_eigenvalue: 0.45472302699373585
  impact_friction_ratio: 0.1908088145934487
  liftoff_velocity: 0.34971864447018325
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3517.33
  max_constraint_violation: 9.45806e-06
  feasible: true
  evaluations: 1836
  seconds: 0.447035
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -9.45806e-06
  constraint.eigenvalue: -0.445277
  constraint.phase_velocity: -0.000158757
  constraint.torque_q31: -0.899412
  constraint.torque_q32: -0.979802
  constraint.torque_q41: -0.729313
  constraint.torque_q42: -0.997594
  constraint.normal_force: -0.783109
  constraint.friction+: -6.33604e-07
  constraint.friction-: -0.443561
  constraint.torso: -0.623824
  constraint.contact_pull: 5.98905e-06
  constraint.reach: -0.4
  constraint.clearance: -7.43009e-07
  constraint.corner_previous_front: -1.71395e-06
  constraint.corner_current_front: -2.2238
  constraint.clearance_mid: -1.44827
  constraint.swing_descent: -5.96455
  constraint.touchdown_forward: -4.04927e-06
  constraint.impact_friction+: -0.678567
  constraint.impact_friction-: -0.303712
  constraint.liftoff: -0.20671
  constraint.speed_min: -0.125787
