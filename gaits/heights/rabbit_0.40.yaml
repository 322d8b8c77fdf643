format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23402366615822615
  theta_minus: 0.27414781952075962
bezier:
  degree: 5
  coefficients:
    q31: [-0.48702694937905477, -0.32854516973201803, -0.1856675029558045, 0.10953586439408212, 0.039343068421991936, 0.13882936509366467]
    q32: [0.13882936509366467, 0.15590490797419548, 0.021169064809572601, -0.68951060700605304, -0.79540843136534489, -0.48702694937905477]
    q41: [0.29413125501453286, 0.15776306716770894, 2.2442386806799947e-20, 7.4583750676815119e-17, 2.3612467922606905e-16, 0.058761597427065541]
    q42: [0.058761597427065541, 0.17257613419243384, 0.5966673801764828, 1.8, 1.1117171309317269, 0.29413125501453286]
properties:
  dtheta_plus: 0.94527348857187798
  step_length: 0.40000000000000002
  step_duration: 0.83305942900434626
  speed: 0.48015782076684604
  max_abs_torque: 18.158086320594251
  min_normal_force_mg: 0.70506035684064861
  max_friction_ratio: 0.38509578708303122
  swing_clearance_mid: 0.11103883184159596
  cost_of_transport: 0.11908371106789596
  torque_cost: 148.62671452751397
  zero_dynamics_eigenvalue: 0.65470614249035453
  impact_friction_ratio: 0.41702343685567178
  liftoff_velocity: 0.42954930186836027
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 148.626
  max_constraint_violation: 2.74213e-06
  feasible: true
  evaluations: 649
  seconds: 0.136781
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.74213e-06
  constraint.eigenvalue: -0.245294
  constraint.phase_velocity: -3.4784
  constraint.torque_q31: -0.985346
  constraint.torque_q32: -0.989757
  constraint.torque_q41: -0.994608
  constraint.torque_q42: -0.997249
  constraint.normal_force: -0.505059
  constraint.friction+: -0.15152
  constraint.friction-: -0.347011
  constraint.clearance: -0.00198107
  constraint.clearance_mid: -1.22078
  constraint.swing_descent: -3.51216
  constraint.impact_friction+: -0.938672
  constraint.impact_friction-: -0.16888
  constraint.liftoff: -0.341147
