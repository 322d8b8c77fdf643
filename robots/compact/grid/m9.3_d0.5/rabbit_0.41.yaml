format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.31206114804390894
  theta_minus: 0.32354982982183955
bezier:
  degree: 5
  coefficients:
    q31: [-0.53614004176361196, -0.49243607217561047, -0.0054451032282466765, -0.072659247404142549, 0.0035732529165162074, 0.18072530305660642]
    q32: [0.18072530305660642, 0.11877365676126272, 0.94274940370196425, -0.87753496227422423, -0.9493015497190046, -0.53614004176361196]
    q41: [0.17668380911792664, 0.31359966481054519, 6.0763112846259112e-17, 1.5731356623735943e-16, 1.6938964879191498e-17, 0.027755425916256873]
    q42: [0.027755425916256873, 0.31834728482767211, 0, 1.2790624980827883, 0.9469300217698966, 0.17668380911792664]
properties:
  dtheta_plus: 1.0147221001928874
  step_length: 0.41166666666666663
  step_duration: 1.0667169640400067
  speed: 0.38591930244321798
  max_abs_torque: 26.112172267749386
  min_normal_force_mg: 0.56001156974596744
  max_friction_ratio: 0.56044621178289034
  swing_clearance_mid: 0.056959461969976477
  cost_of_transport: 0.11400295172550629
  torque_cost: 349.32090102397444
  zero_dynamics_eigenvalue: 0.58862832905300988
  impact_friction_ratio: 0.32079061746015425
  liftoff_velocity: 0.36104189472081516
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.5 m) (step 0.411667 m, degree 5, started from the neighbouring load's rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 349.317
  max_constraint_violation: 5.99817e-06
  feasible: true
  evaluations: 518
  seconds: 0.0897811
  nlopt_status: 3
  settings.step_length: 0.411667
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
  constraint.periodicity: -5.99817e-06
  constraint.eigenvalue: -0.311372
  constraint.phase_velocity: -1.27141
  constraint.torque_q31: -0.969799
  constraint.torque_q32: -0.976132
  constraint.torque_q41: -0.989727
  constraint.torque_q42: -0.998631
  constraint.normal_force: -0.360007
  constraint.friction+: -0.0221481
  constraint.friction-: -0.50219
  constraint.clearance: 5.52767e-07
  constraint.clearance_mid: -0.389255
  constraint.swing_descent: -2.19843
  constraint.impact_friction+: -0.876782
  constraint.impact_friction-: -0.265865
  constraint.liftoff: -0.199905
