format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.095324996135764381
  theta_minus: 0.49921298737415276
bezier:
  degree: 5
  coefficients:
    q31: [-0.019184629373757173, 0.19246610490733473, 0.059040218504506928, 0.32800657102887504, 0.13564867285449614, 0.085504981009010578]
    q32: [0.085504981009010578, -0.050085210833432176, -0.64990968501340096, -0.29552140571951746, -0.26335943651360211, -0.019184629373757173]
    q41: [0.14456346180289303, -0.1791650190830858, 2.5097693760624551e-18, 0.34723655171985607, 0.82959184976034739, 1.1242602080571917]
    q42: [1.1242602080571917, 1.4589164988040393, 1.8, 1.8, 1.0916166192343708, 0.14456346180289303]
properties:
  dtheta_plus: 0.6426109695460448
  step_length: 0.39999999999999991
  step_height: -0.20000000000000001
  step_duration: 0.69986360473372744
  speed: 0.57153993620254806
  max_abs_torque: 29.870745493525753
  min_normal_force_mg: 0.19999621301945275
  max_friction_ratio: 0.24409775823530422
  swing_clearance_mid: 0.24268423283904195
  cost_of_transport: 0.34130040779083687
  torque_cost: 287.17173786449479
  zero_dynamics_eigenvalue: 0.21612895219704772
  impact_friction_ratio: 0.16927166789391421
  liftoff_velocity: 0.61427131706275706
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 287.172
  max_constraint_violation: 4.0511e-06
  feasible: true
  evaluations: 731
  seconds: 0.119492
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -1.4424e-06
  constraint.eigenvalue: -0.683871
  constraint.phase_velocity: -5.23412
  constraint.torque_q31: -0.994169
  constraint.torque_q32: -0.993227
  constraint.torque_q41: -0.989014
  constraint.torque_q42: -0.960344
  constraint.normal_force: 4.0511e-06
  constraint.friction+: -0.0984459
  constraint.friction-: -0.0784501
  constraint.torso: -0.726483
  constraint.reach: -0.4
  constraint.clearance: -1.0915e-06
  constraint.corner_previous_front: -0.117961
  constraint.corner_current_front: -3.52549
  constraint.clearance_mid: -3.85368
  constraint.swing_descent: -7.84322
  constraint.impact_friction+: -0.659885
  constraint.impact_friction-: -0.32609
  constraint.liftoff: -0.274481
  constraint.speed_min: -0.905135
