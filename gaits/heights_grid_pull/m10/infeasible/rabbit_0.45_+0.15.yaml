format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38990944138545436
  theta_minus: 0.25589942249648512
bezier:
  degree: 5
  coefficients:
    q31: [-1.2821336939079619, -1.9885321453577487, -0.95062564396175253, 0.22175650088642443, 0.27771211773060206, -0.22154581744856378]
    q32: [-0.22154581744856378, -0.97032310593208937, 1.5, -1.3690943810501957, -1.5, -1.2821336939079619]
    q41: [1.2000012, 1.5713951399438273, 0, 1.2076739011956024, 0, 0.37044317484508249]
    q42: [0.37044317484508249, 0.86811732815508647, 1.8, 1.8, 1.7999999959397883, 1.2000012]
properties:
  dtheta_plus: 0.43605956388623124
  step_length: 0.4499999999999999
  step_height: 0.14999999999999999
  step_duration: 419776.53708092077
  speed: 1.0719989333592814e-06
  max_abs_torque: 126.55937791641389
  min_normal_force_mg: 0.68792234880325709
  max_friction_ratio: 0.45826885466931366
  swing_clearance_mid: 0.27401146706488316
  cost_of_transport: 1.1045467221429279
  torque_cost: 4717855773.3935776
  zero_dynamics_eigenvalue: 0.40837366420875781
  impact_friction_ratio: 0.21631187020601916
  liftoff_velocity: 0.067982217950155077
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 21658
  max_constraint_violation: 0.18564
  feasible: false
  evaluations: 1999
  seconds: 0.521527
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -0.18564
  constraint.eigenvalue: -0.491626
  constraint.phase_velocity: -0.023458
  constraint.torque_q31: 0.00565251
  constraint.torque_q32: -0.580668
  constraint.torque_q41: 0.00626755
  constraint.torque_q42: -0.958896
  constraint.normal_force: -0.406718
  constraint.friction+: 0.00221732
  constraint.friction-: 0.061838
  constraint.torso: 0.0101779
  constraint.contact_pull: 0.048321
  constraint.reach: 8.39341e-08
  constraint.clearance: 0.0301436
  constraint.corner_current_back: -4.2642
  constraint.corner_target_near: -2.51192
  constraint.clearance_mid: -4.48023
  constraint.swing_descent: -19.7544
  constraint.touchdown_forward: -6.01179
  constraint.impact_friction+: -0.277275
  constraint.impact_friction-: -0.70012
  constraint.liftoff: -0.113882
  constraint.speed_min: 8.15899e-05
