format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34517353561523917
  theta_minus: 0.26401048262863391
bezier:
  degree: 5
  coefficients:
    q31: [-1.0968518452834499, -1.6693554387602143, -0.9136549316248106, 0.52927713305914892, 0.27330493121401256, -0.063670825703123546]
    q32: [-0.063670825703123546, -0.64093403276145122, 1.1631285488138727, -1.3928572497194491, -1.4999985, -1.0968518452834499]
    q41: [0.93817092211375863, 1.0957624874895968, 4.3608961893795619e-21, 3.8281918748954121e-21, 1.971998580326418e-21, 0.090176919440851933]
    q42: [0.090176919440851933, 0.23689809784161331, 1.8, 1.72739714829325, 1.8, 0.93817092211375863]
properties:
  dtheta_plus: 0.49138455738493964
  step_length: 0.45000000000000001
  step_height: 0.10000000000000001
  step_duration: 1.4999932696781948
  speed: 0.30000134607040069
  max_abs_torque: 109.10597850417938
  min_normal_force_mg: 1.1691039092866866
  max_friction_ratio: 0.36256741707866313
  swing_clearance_mid: 0.27501587877666622
  cost_of_transport: 0.65521973647493759
  torque_cost: 7549.5368302720117
  zero_dynamics_eigenvalue: 0.54599457707726262
  impact_friction_ratio: 0.1721097508716353
  liftoff_velocity: 0.11469386141897517
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7549.54
  max_constraint_violation: 2.76943e-06
  feasible: true
  evaluations: 3699
  seconds: 1.29967
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: 2.12293e-07
  constraint.eigenvalue: -0.354005
  constraint.phase_velocity: -0.701979
  constraint.torque_q31: -0.832007
  constraint.torque_q32: -0.788898
  constraint.torque_q41: -0.470928
  constraint.torque_q42: -0.970477
  constraint.normal_force: -0.969104
  constraint.friction+: -0.418935
  constraint.friction-: -0.247673
  constraint.torso: -1.28872e-07
  constraint.clearance: 1.61198e-07
  constraint.corner_current_back: -4.34671
  constraint.corner_target_near: -2.80907
  constraint.clearance_mid: -4.50032
  constraint.swing_descent: -20.8996
  constraint.impact_friction+: -0.323139
  constraint.impact_friction-: -0.662371
  constraint.liftoff: -0.181981
  constraint.speed_min: 2.76943e-06
