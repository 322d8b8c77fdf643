format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33663535092536789
  theta_minus: 0.24817490418223004
bezier:
  degree: 5
  coefficients:
    q31: [-0.89660087793199272, -1.0394864889654101, -0.4477446759874239, 0.43275119930673245, -0.10398973954921513, -0.068924194411360135]
    q32: [-0.068924194411360135, -0.29376796138607936, -0.0091145045330378472, -1.4588023855161718, -1.4999999999999949, -0.89660087793199272]
    q41: [0.56817552975234786, 0.62378769615917584, 0, 6.5410058391406996e-20, 5.6959760300994867e-20, 0.08244267292627866]
    q42: [0.08244267292627866, 0.27203374365364735, 1.7999999999999992, 1.8, 1.5108593754696842, 0.56817552975234786]
properties:
  dtheta_plus: 0.66406875581238411
  step_length: 0.45000000000000007
  step_height: 0.050000000000000003
  step_duration: 1.3296571074985848
  speed: 0.33843311742721538
  max_abs_torque: 66.355253524438126
  min_normal_force_mg: 1.1800332039668493
  max_friction_ratio: 0.34131777215971226
  swing_clearance_mid: 0.19301873025114918
  cost_of_transport: 0.39434073067237974
  torque_cost: 3096.5115401256739
  zero_dynamics_eigenvalue: 0.58314515355494023
  impact_friction_ratio: 0.076319994448057343
  liftoff_velocity: 0.26593235278378674
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, height 0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3096.51
  max_constraint_violation: 2.54847e-06
  feasible: true
  evaluations: 1760
  seconds: 0.300948
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.05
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
  constraint.periodicity: -2.54847e-06
  constraint.eigenvalue: -0.316855
  constraint.phase_velocity: -0.597295
  constraint.torque_q31: -0.805462
  constraint.torque_q32: -0.932935
  constraint.torque_q41: -0.86731
  constraint.torque_q42: -0.985348
  constraint.normal_force: -0.980032
  constraint.friction+: -0.18725
  constraint.friction-: -0.422684
  constraint.torso: -0.402313
  constraint.contact_pull: -0.582253
  constraint.reach: -0.377491
  constraint.clearance: -3.03557e-09
  constraint.corner_current_back: -3.59614
  constraint.corner_target_near: -2.1599
  constraint.clearance_mid: -2.86037
  constraint.swing_descent: -13.351
  constraint.touchdown_forward: 1.34072e-08
  constraint.impact_friction+: -0.574649
  constraint.impact_friction-: -0.422451
  constraint.liftoff: -0.255392
  constraint.speed_min: -0.128144
