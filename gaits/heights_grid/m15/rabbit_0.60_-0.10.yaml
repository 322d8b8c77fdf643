format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22664107651230039
  theta_minus: 0.55556142666694419
bezier:
  degree: 5
  coefficients:
    q31: [-0.25865405605906849, -0.02503053933744695, 0.080622397516790692, 0.12866510159437983, 0.35552427060385272, 0.51584525810564552]
    q32: [0.51584525810564552, 0.41348008492022892, -0.1324582054317012, -0.84756460047883941, -0.69533633145284923, -0.25865405605906849]
    q41: [0.13944894061240851, -0.033867730574772326, 2.4875875353201106e-16, 2.8451257010098671e-16, 0, 0.15485531864146962]
    q42: [0.15485531864146962, 0.56816659423941951, 1.8, 1.8, 1.2775005157523218, 0.13944894061240851]
properties:
  dtheta_plus: 1.2185302375583922
  step_length: 0.59999999999999987
  step_height: -0.10000000000000001
  step_duration: 0.69999750041307962
  speed: 0.8571459178724643
  max_abs_torque: 25.181828971549308
  min_normal_force_mg: 0.32084408034225181
  max_friction_ratio: 0.5000274547365795
  swing_clearance_mid: 0.23256269784575953
  cost_of_transport: 0.16758950145398674
  torque_cost: 108.68550962648068
  zero_dynamics_eigenvalue: 0.38724930307231242
  impact_friction_ratio: 0.32694907324292194
  liftoff_velocity: 0.71257174738115325
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 108.686
  max_constraint_violation: 8.83579e-06
  feasible: true
  evaluations: 665
  seconds: 0.117016
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.1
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
  constraint.periodicity: 6.45158e-07
  constraint.eigenvalue: -0.512751
  constraint.phase_velocity: -14.5543
  constraint.torque_q31: -0.994642
  constraint.torque_q32: -0.993821
  constraint.torque_q41: -0.999251
  constraint.torque_q42: -0.971817
  constraint.normal_force: -0.120844
  constraint.friction+: 8.83579e-06
  constraint.friction-: -0.320853
  constraint.torso: -0.921367
  constraint.clearance: 9.77568e-07
  constraint.corner_previous_front: -0.309836
  constraint.corner_current_front: -3.49518
  constraint.clearance_mid: -3.65125
  constraint.swing_descent: -2.99324
  constraint.impact_friction+: -0.786005
  constraint.impact_friction-: -0.164483
  constraint.liftoff: -0.299841
  constraint.speed_min: -1.85715
