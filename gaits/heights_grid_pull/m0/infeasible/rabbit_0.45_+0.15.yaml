format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37957826093477187
  theta_minus: 0.26281830838523179
bezier:
  degree: 5
  coefficients:
    q31: [-1.2744891044705842, -1.9869545756664047, -0.76389753808452043, -0.13184900258775525, 0.40357192591092245, -0.18706564193447378]
    q32: [-0.18706564193447378, -0.95601083529578923, 1.5, -0.74909402420126259, -1.485803050607756, -1.2744891044705842]
    q41: [1.2000012, 1.4521989805558861, 0, 1.7999999912276323, 0, 0.30994741356778621]
    q42: [0.30994741356778621, 0.67402603447270326, 1.8, 1.8, 1.7999999990813498, 1.2000012]
properties:
  dtheta_plus: 0.4581565958906888
  step_length: 0.45000000000000007
  step_height: 0.14999999999999999
  step_duration: 437901.16673518607
  speed: 1.0276291414225223e-06
  max_abs_torque: 112.54092822172734
  min_normal_force_mg: 0.53266239657482373
  max_friction_ratio: 0.63091364807738859
  swing_clearance_mid: 0.28840729800612214
  cost_of_transport: 1.108202011685766
  torque_cost: 5903846127.7794619
  zero_dynamics_eigenvalue: 0.42128624613266852
  impact_friction_ratio: 0.29610908798901081
  liftoff_velocity: 0.094518825431926648
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 19762.5
  max_constraint_violation: 0.351107
  feasible: false
  evaluations: 1655
  seconds: 0.461818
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
  constraint.periodicity: -0.223594
  constraint.eigenvalue: -0.478714
  constraint.phase_velocity: 0.000222062
  constraint.torque_q31: 0.256931
  constraint.torque_q32: -0.387636
  constraint.torque_q41: -0.196321
  constraint.torque_q42: -0.944261
  constraint.normal_force: -0.248503
  constraint.friction+: 0.351107
  constraint.friction-: 0.186189
  constraint.torso: 0.00151331
  constraint.contact_pull: -0.00215463
  constraint.reach: 2.47522e-07
  constraint.clearance: 0.0269733
  constraint.corner_current_back: -3.83009
  constraint.corner_target_near: -1.95295
  constraint.clearance_mid: -4.76815
  constraint.swing_descent: -21.3422
  constraint.touchdown_forward: -11.5411
  constraint.impact_friction+: -0.1955
  constraint.impact_friction-: -0.763347
  constraint.liftoff: -0.170246
  constraint.speed_min: -0.0935565
