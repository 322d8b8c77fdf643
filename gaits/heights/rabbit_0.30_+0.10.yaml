format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25898884400085914
  theta_minus: 0.14673997647388554
bezier:
  degree: 5
  coefficients:
    q31: [-1.3146407624568583, -2.4538930044436063, -0.50219293483154326, -1.2699820520177745, 0.27948327994397898, -0.47379087124425079]
    q32: [-0.47379087124425079, -1.3987161960801497, 0.7005657680996501, 0.33371028006306358, -1.4535975971599049, -1.3146407624568583]
    q41: [0.93099365210135299, 0.65295993399977204, 0.05184573847576153, 0.13609481432772927, 0.82883757650086043, 0.060751510625627433]
    q42: [0.060751510625627433, -0.72126412844414955, 1.7141560000553113, 1.7990551941893389, 1.7985329910789352, 0.93099365210135299]
properties:
  dtheta_plus: 0.21329166495026608
  step_length: 0.30000000000000004
  step_height: 0.10000000000000001
  step_duration: 1.3293868581725257
  speed: 0.22566794470377299
  max_abs_torque: 125.22439980494596
  min_normal_force_mg: 0.6976379402730849
  max_friction_ratio: 0.56746689923411875
  swing_clearance_mid: 0.55918591215335023
  cost_of_transport: 1.3473874252455063
  torque_cost: 11651.589856118031
  zero_dynamics_eigenvalue: 0.64981961967607738
  impact_friction_ratio: 0.51769121671032159
  liftoff_velocity: 0.15454838454505648
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.3 m, height 0.1 m, degree 5, started from rabbit_0.30_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9960.99
  max_constraint_violation: 1.24645e-06
  feasible: true
  evaluations: 8489
  seconds: 1.3398
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: 1.24645e-06
  constraint.eigenvalue: -0.25018
  constraint.phase_velocity: -0.137329
  constraint.torque_q31: -0.783259
  constraint.torque_q32: -0.907795
  constraint.torque_q41: -0.907314
  constraint.torque_q42: -0.981665
  constraint.normal_force: -0.497638
  constraint.friction+: -0.391614
  constraint.friction-: -0.212966
  constraint.clearance: -0.0026157
  constraint.corner_current_back: -3.78402
  constraint.corner_target_near: -1.26896
  constraint.clearance_mid: -10.1837
  constraint.swing_descent: -38.4266
  constraint.impact_friction+: -0.0730947
  constraint.impact_friction-: -0.992571
  constraint.liftoff: -0.690319
