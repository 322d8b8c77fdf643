format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36409808762120743
  theta_minus: 0.32200513969170447
bezier:
  degree: 5
  coefficients:
    q31: [-1.1403764421494884, -1.9766439043031991, -0.49531334606189853, 0.41131871498737532, 0.48205001473678705, -0.071138240084187732]
    q32: [-0.071138240084187732, -0.94548172469775205, 0.64538317810619261, -1.264426551530373, -1.2904365158115776, -1.1403764421494884]
    q41: [1.0173398501312358, 1.2962433584131718, 0, 0.06552893963486163, 1.0257039595657543e-22, 0.25106990062645818]
    q42: [0.25106990062645818, 0.60583874726042786, 1.8, 0.93048583318363809, 1.8, 1.0173398501312358]
properties:
  dtheta_plus: 0.53550648205973173
  step_length: 0.5
  step_height: 0.10000000000000001
  step_duration: 1.2908169451189422
  speed: 0.38735159302849681
  max_abs_torque: 73.640634090290334
  min_normal_force_mg: 0.67859721798894412
  max_friction_ratio: 0.33378815392094113
  swing_clearance_mid: 0.16131680800755699
  cost_of_transport: 0.56663425343038443
  torque_cost: 4317.3658747503177
  zero_dynamics_eigenvalue: 0.44724730213378
  impact_friction_ratio: 0.13782580020545479
  liftoff_velocity: 0.13525456882677753
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4317.36
  max_constraint_violation: 2.04141e-06
  feasible: true
  evaluations: 3811
  seconds: 0.712958
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -2.04141e-06
  constraint.eigenvalue: -0.452753
  constraint.phase_velocity: -1.59078
  constraint.torque_q31: -0.877027
  constraint.torque_q32: -0.918545
  constraint.torque_q41: -0.75898
  constraint.torque_q42: -0.987121
  constraint.normal_force: -0.478597
  constraint.friction+: -0.264088
  constraint.friction-: -0.206628
  constraint.torso: 2.31792e-12
  constraint.contact_pull: -0.18732
  constraint.reach: -3.10862e-13
  constraint.clearance: -7.26919e-13
  constraint.corner_current_back: -2.81944
  constraint.corner_target_near: -2.61167
  constraint.clearance_mid: -2.22634
  constraint.swing_descent: -18.6316
  constraint.touchdown_forward: -4.20157
  constraint.impact_friction+: -0.358783
  constraint.impact_friction-: -0.631853
  constraint.liftoff: -0.183398
  constraint.speed_min: -0.291218
