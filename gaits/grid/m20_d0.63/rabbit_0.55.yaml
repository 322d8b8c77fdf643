format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34027001095820836
  theta_minus: 0.36485378200938862
bezier:
  degree: 5
  coefficients:
    q31: [-0.60271122372428931, -0.59496530096516775, 0.03970889962661301, -0.08961064437018991, 0.01956844051088822, 0.22530038999754254]
    q32: [0.22530038999754254, 0.19267860388340921, 1.0521820688983849, -1.086522713464922, -1.053066355596854, -0.60271122372428931]
    q41: [0.26965684688568325, 0.44302787252825299, 3.045952474440016e-16, 2.011926466560139e-16, 3.670964505294462e-17, 0.023881205377213471]
    q42: [0.023881205377213471, 0.24755266343385388, 1.2256857737036454e-16, 1.8, 1.2322808714944169, 0.26965684688568325]
properties:
  dtheta_plus: 0.84652343099627392
  step_length: 0.55000000000000004
  step_duration: 1.2465538160052922
  speed: 0.44121641034522735
  max_abs_torque: 57.234105438921915
  min_normal_force_mg: 0.54628884351055762
  max_friction_ratio: 0.59992930017315171
  swing_clearance_mid: 0.10383423131708019
  cost_of_transport: 0.23791097396347377
  torque_cost: 1298.0214076159314
  zero_dynamics_eigenvalue: 0.5268865866923631
  impact_friction_ratio: 0.39484202940789975
  liftoff_velocity: 0.39275809117777649
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.63 m) (step 0.55 m, degree 5, started from the neighbouring load's rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:57:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1298.01
  max_constraint_violation: 8.13783e-06
  feasible: true
  evaluations: 479
  seconds: 0.21263
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -8.13783e-06
  constraint.eigenvalue: -0.373113
  constraint.phase_velocity: -0.906779
  constraint.torque_q31: -0.855866
  constraint.torque_q32: -0.948754
  constraint.torque_q41: -0.986399
  constraint.torque_q42: -0.989929
  constraint.normal_force: -0.346281
  constraint.friction+: -3.55072e-05
  constraint.friction-: -0.655502
  constraint.clearance: -0.103276
  constraint.clearance_mid: -1.07668
  constraint.swing_descent: -3.30287
  constraint.impact_friction+: -0.925324
  constraint.impact_friction-: -0.190822
  constraint.liftoff: -0.208891
