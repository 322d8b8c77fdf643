format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43620748188491121
  theta_minus: 0.28716222871074548
bezier:
  degree: 5
  coefficients:
    q31: [-1.4008131562950574, -2.5078176806552905, -0.48290549676706351, -1.1597035176361508, 0.27639895837667433, -0.29927284103082341]
    q32: [-0.29927284103082341, -1.4011117933941291, 1.4999999999778286, -1.5, -1.4999837434242911, -1.4008131562950574]
    q41: [1.2000012, 1.8341704014586755, 6.552926464213516e-11, 1.7064325168865571, 0, 0.44365999066284528]
    q42: [0.44365999066284528, 1.203003426409494, 1.7999999999937799, 1.7999999999973901, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.33467586528238424
  step_length: 0.49999999999999978
  step_height: 0.14999999999999999
  step_duration: 529266.13780020853
  speed: 9.4470430713393506e-07
  max_abs_torque: 99.791414672075661
  min_normal_force_mg: 0.73562772650288766
  max_friction_ratio: 0.3041371600124721
  swing_clearance_mid: 0.31467069938177356
  cost_of_transport: 0.98103791804146978
  torque_cost: 4955694136.1639681
  zero_dynamics_eigenvalue: 0.34696994878411741
  impact_friction_ratio: 0.11769109476871553
  liftoff_velocity: 0.049929120755352968
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 16529.2
  max_constraint_violation: 0.317481
  feasible: false
  evaluations: 2784
  seconds: 0.495631
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.15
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
  constraint.periodicity: -0.317481
  constraint.eigenvalue: -0.55303
  constraint.phase_velocity: -4.44961
  constraint.torque_q31: -0.678442
  constraint.torque_q32: -0.911891
  constraint.torque_q41: -0.294001
  constraint.torque_q42: -0.986241
  constraint.normal_force: -0.378907
  constraint.friction+: -0.280326
  constraint.friction-: -0.258118
  constraint.torso: 0.22548
  constraint.reach: -0.4
  constraint.clearance: 0.0238544
  constraint.corner_current_back: -4.06955
  constraint.corner_target_near: -1.09777
  constraint.clearance_mid: -5.29341
  constraint.swing_descent: -18.0285
  constraint.impact_friction+: -0.379688
  constraint.impact_friction-: -0.613457
  constraint.liftoff: -0.0860152
  constraint.speed_min: -0.42444
