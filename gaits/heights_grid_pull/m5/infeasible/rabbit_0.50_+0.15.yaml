format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43443863606437716
  theta_minus: 0.27382436278864219
bezier:
  degree: 5
  coefficients:
    q31: [-1.2599701287583847, -2.014654629795571, -0.78213744236110949, 0.14601116399186678, 0.39025037410763969, -0.11100329678787649]
    q32: [-0.11100329678787649, -0.84201763499680193, 1.08890631232143, -0.72081801362273268, -1.4997633194819435, -1.2599701287583847]
    q41: [1.1208135298767408, 1.4122232066138141, 0.0027168463682703935, 0.91349743764751112, 0.051368143306104438, 0.23940586364176303]
    q42: [0.23940586364176303, 0.48564381962629022, 1.7999999999998035, 1.7999999999985992, 1.7944394000985437, 1.1208135298767408]
properties:
  dtheta_plus: 0.36661499655734103
  step_length: 0.5
  step_height: 0.14999999999999999
  step_duration: 602024.02381679439
  speed: 8.3053164029905571e-07
  max_abs_torque: 78.309883687968082
  min_normal_force_mg: 0.87003806556307439
  max_friction_ratio: 0.34367310982798693
  swing_clearance_mid: 0.2904040419383177
  cost_of_transport: 0.73757204805667043
  torque_cost: 2954760542.6273327
  zero_dynamics_eigenvalue: 0.43331938902548744
  impact_friction_ratio: 0.17935097092496535
  liftoff_velocity: 0.067760164480375432
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 11699.4
  max_constraint_violation: 0.389708
  feasible: false
  evaluations: 2601
  seconds: 0.722459
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -0.389708
  constraint.eigenvalue: -0.466681
  constraint.phase_velocity: -1.70752
  constraint.torque_q31: -0.477666
  constraint.torque_q32: -0.702778
  constraint.torque_q41: -0.294805
  constraint.torque_q42: -0.95658
  constraint.normal_force: -0.538226
  constraint.friction+: -0.100989
  constraint.friction-: -0.00988247
  constraint.torso: -0.00199403
  constraint.contact_pull: 0.109594
  constraint.reach: -0.167401
  constraint.clearance: 0.0643414
  constraint.corner_current_back: -4.36284
  constraint.corner_target_near: -1.84388
  constraint.clearance_mid: -4.80808
  constraint.swing_descent: -20.0281
  constraint.touchdown_forward: -7.87724
  constraint.impact_friction+: -0.315613
  constraint.impact_friction-: -0.668681
  constraint.liftoff: -0.145301
  constraint.speed_min: -0.336028
