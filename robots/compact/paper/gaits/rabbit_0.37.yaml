format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 10
  load_position: 0.17999999999999999
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.2772723495019826
  theta_minus: 0.29227853521450287
bezier:
  degree: 5
  coefficients:
    q31: [-0.51262187938986548, -0.38436725027155827, -0.038069701059739683, -0.022608249984546174, -0.014674110991251042, 0.14453082800670128]
    q32: [0.14453082800670128, 0.13013770266065355, 0.64628036165769365, -0.77416037748606858, -0.95959864284793939, -0.51262187938986548]
    q41: [0.19046485744187786, 0.16128500794032702, 9.7617688434861131e-17, 0, 0.0022205708901671048, 0.029909088547723898]
    q42: [0.029909088547723898, 0.22649547947516119, 0, 1.2918432640392297, 1.1009736605245481, 0.19046485744187786]
properties:
  dtheta_plus: 1.0279353128052986
  step_length: 0.37
  step_duration: 0.95772614378117527
  speed: 0.38633173209536914
  max_abs_torque: 19.41527518599403
  min_normal_force_mg: 0.7489202727985127
  max_friction_ratio: 0.43533090024958293
  swing_clearance_mid: 0.048854680907689629
  cost_of_transport: 0.10474084040334634
  torque_cost: 186.52090666912272
  zero_dynamics_eigenvalue: 0.63803017501263015
  impact_friction_ratio: 0.29605431036579838
  liftoff_velocity: 0.36309055465430584
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact/paper --design-load 10 (step 0.37 m, degree 5, started from rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: e4d74ab-dirty
  date: 2026-12-22T08:18:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 186.519
  max_constraint_violation: 3.66699e-06
  feasible: true
  evaluations: 564
  seconds: 0.103361
  nlopt_status: 3
  settings.step_length: 0.37
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.041
  settings.clearance_floor: 0.049
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.66699e-06
  constraint.eigenvalue: -0.26197
  constraint.phase_velocity: -1.77889
  constraint.torque_q31: -0.983246
  constraint.torque_q32: -0.986408
  constraint.torque_q41: -0.993764
  constraint.torque_q42: -0.998245
  constraint.normal_force: -0.548918
  constraint.friction+: -0.123323
  constraint.friction-: -0.488855
  constraint.clearance: 8.9213e-07
  constraint.clearance_mid: -0.191578
  constraint.swing_descent: -2.12387
  constraint.impact_friction+: -0.859192
  constraint.impact_friction-: -0.291442
  constraint.liftoff: -0.232235
