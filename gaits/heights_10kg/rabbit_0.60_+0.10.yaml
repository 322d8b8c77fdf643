format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.45593425535716819
  theta_minus: 0.36130302967872446
bezier:
  degree: 5
  coefficients:
    q31: [-1.4596889102522081, -2.2284889519306716, -1.4602550552564324, 0.79312602998598192, -0.11534773825622295, -0.24256908752884843]
    q32: [-0.24256908752884843, -0.59607055735365833, 0.31008428557135587, -0.57932053052104382, -1.5, -1.4596889102522081]
    q41: [0.89536983799840386, 1.35617641398602, 9.8269056771299688e-22, 0, 0.36842564500027902, 0.095604762623469661]
    q42: [0.095604762623469661, -0.24812371099204161, 1.7999718549417285, 0.65731527224241459, 1.676888816949839, 0.89536983799840386]
properties:
  dtheta_plus: 0.71554692591216429
  step_length: 0.59999999999999998
  step_height: 0.10000000000000001
  step_duration: 1.4342855727011963
  speed: 0.41832673452192465
  max_abs_torque: 92.163805920495179
  min_normal_force_mg: 0.8462191883714576
  max_friction_ratio: 0.43096774340812205
  swing_clearance_mid: 0.17007717783755455
  cost_of_transport: 0.52700916877024684
  torque_cost: 5836.7118930197939
  zero_dynamics_eigenvalue: 0.41955106523127761
  impact_friction_ratio: 0.22197892338823791
  liftoff_velocity: 0.10491318296057844
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5836.71
  max_constraint_violation: 1.62107e-06
  feasible: true
  evaluations: 2618
  seconds: 0.610641
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -1.62107e-06
  constraint.eigenvalue: -0.480449
  constraint.phase_velocity: -2.67619
  constraint.torque_q31: -0.737283
  constraint.torque_q32: -0.825565
  constraint.torque_q41: -0.62248
  constraint.torque_q42: -0.969364
  constraint.normal_force: -0.646219
  constraint.friction+: -0.121947
  constraint.friction-: -0.118301
  constraint.clearance: -3.53884e-13
  constraint.corner_current_back: -2.06164
  constraint.corner_target_near: -0.341451
  constraint.clearance_mid: -2.40154
  constraint.swing_descent: -10.4485
  constraint.impact_friction+: -0.704823
  constraint.impact_friction-: -0.271415
  constraint.liftoff: -0.104004
