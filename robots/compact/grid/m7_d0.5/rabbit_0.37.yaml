format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.27681376738442803
  theta_minus: 0.29282226628725322
bezier:
  degree: 5
  coefficients:
    q31: [-0.47942987517512581, -0.35965995605900819, -0.015667051513291855, -0.046906698632956406, 0.026165140206563447, 0.18098576437398362]
    q32: [0.18098576437398362, 0.16401981010558092, 0.69036690030635339, -0.86422414801676783, -0.8976997039071386, -0.47942987517512581]
    q41: [0.19662959530418364, 0.19834359896284501, 0, 0, 0, 0.030252685487304143]
    q42: [0.030252685487304143, 0.2483504579166079, 0, 1.34733012412998, 1.0328522532131101, 0.19662959530418364]
properties:
  dtheta_plus: 1.0260486629008072
  step_length: 0.37
  step_duration: 0.95912814603157692
  speed: 0.38576701302207295
  max_abs_torque: 17.928325641830725
  min_normal_force_mg: 0.66906713145724295
  max_friction_ratio: 0.44097497897903776
  swing_clearance_mid: 0.048947617839627311
  cost_of_transport: 0.10282918107382895
  torque_cost: 190.42958784401026
  zero_dynamics_eigenvalue: 0.6340855345266968
  impact_friction_ratio: 0.29536382536123024
  liftoff_velocity: 0.35637710788593241
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.5 m) (step 0.37 m, degree 5, started from the neighbouring load's rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 190.427
  max_constraint_violation: 5.32921e-06
  feasible: true
  evaluations: 521
  seconds: 0.170135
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
  constraint.periodicity: -5.32921e-06
  constraint.eigenvalue: -0.265914
  constraint.phase_velocity: -1.68528
  constraint.torque_q31: -0.986153
  constraint.torque_q32: -0.985714
  constraint.torque_q41: -0.994506
  constraint.torque_q42: -0.998686
  constraint.normal_force: -0.469063
  constraint.friction+: -0.106396
  constraint.friction-: -0.478213
  constraint.clearance: 8.0751e-07
  constraint.clearance_mid: -0.193844
  constraint.swing_descent: -2.26707
  constraint.impact_friction+: -0.858691
  constraint.impact_friction-: -0.292159
  constraint.liftoff: -0.21802
