format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43821282155912977
  theta_minus: 0.3835038970993751
bezier:
  degree: 5
  coefficients:
    q31: [-1.2890444947323787, -1.9722328319803837, -0.61047698060498867, 0.4382565771670307, 0.19148392240966361, -0.0046318697300605227]
    q32: [-0.0046318697300605227, -0.45212304532748937, 1.3516132541690753, -1.5, -1.5, -1.2890444947323787]
    q41: [0.96479473042013908, 1.4842044092042652, 5.8551152478953511e-20, 2.0752307207730358e-19, 3.0575348297038479e-16, 0.039402917732512366]
    q42: [0.039402917732512366, 0.13941325573124935, 1.5526342945996099, 0.91949828722541527, 1.5460467638445168, 0.96479473042013908]
properties:
  dtheta_plus: 0.71469575296133481
  step_length: 0.59999999999999987
  step_height: 0.10000000000000001
  step_duration: 1.4131651971191839
  speed: 0.4245788116089565
  max_abs_torque: 117.69660171728586
  min_normal_force_mg: 1.0191925679597069
  max_friction_ratio: 0.41905592554586185
  swing_clearance_mid: 0.14703290628148807
  cost_of_transport: 0.61865012263767949
  torque_cost: 7506.4246180209084
  zero_dynamics_eigenvalue: 0.41772646974571187
  impact_friction_ratio: 0.0019950267575470906
  liftoff_velocity: 0.086288219071261052
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7506.42
  max_constraint_violation: 4.88822e-06
  feasible: true
  evaluations: 3992
  seconds: 0.978172
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -1.73817e-07
  constraint.eigenvalue: -0.482274
  constraint.phase_velocity: -1.28678
  constraint.torque_q31: -0.700203
  constraint.torque_q32: -0.774143
  constraint.torque_q41: -0.391753
  constraint.torque_q42: -0.969739
  constraint.normal_force: -0.819193
  constraint.friction+: -0.136517
  constraint.friction-: -0.161906
  constraint.torso: 4.88822e-06
  constraint.contact_pull: -0.463979
  constraint.reach: -0.293413
  constraint.clearance: -6.80611e-08
  constraint.corner_current_back: -2.12405
  constraint.corner_target_near: -2.16243
  constraint.clearance_mid: -1.94066
  constraint.swing_descent: -12.7306
  constraint.touchdown_forward: -2.39369e-08
  constraint.impact_friction+: -0.498004
  constraint.impact_friction-: -0.501994
  constraint.liftoff: -0.0829953
  constraint.speed_min: -0.415266
