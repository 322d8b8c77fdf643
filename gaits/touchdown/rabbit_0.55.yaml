format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34755754943190531
  theta_minus: 0.35538350769421512
bezier:
  degree: 5
  coefficients:
    q31: [-0.77784285769550343, -0.98702613075135126, -0.47054080617444077, 0.26347223412559323, -0.12931152935532073, -0.012627520543972426]
    q32: [-0.012627520543972426, -0.075219844600080188, -0.33214547588501681, -0.76064499729423452, -0.8566252131531864, -0.77784285769550343]
    q41: [0.15434461129460808, 0.60582311068733952, 0, 0, 0, 0.029796051243786897]
    q42: [0.029796051243786897, 0.15409460704832995, 1.4378008330208734, 1.6161794718766389, 0.051783002910760045, 0.15434461129460808]
properties:
  dtheta_plus: 0.98679328863791416
  step_length: 0.55000000000000004
  step_duration: 1.0825866705847065
  speed: 0.50804246435340306
  max_abs_torque: 38.967505726398592
  min_normal_force_mg: 0.590086934682718
  max_friction_ratio: 0.59999995707226639
  swing_clearance_mid: 0.10973613958556644
  cost_of_transport: 0.11599393702118103
  torque_cost: 624.37318260898189
  zero_dynamics_eigenvalue: 0.55970004140148377
  impact_friction_ratio: 0.26027776308469552
  liftoff_velocity: 0.42251953771175604
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --touchdown-forward 0 --out gaits/touchdown (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 2431fc5
  date: 2026-12-22T10:09:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 624.372
  max_constraint_violation: 1.84445e-06
  feasible: true
  evaluations: 1581
  seconds: 0.243187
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
  constraint.periodicity: -1.84445e-06
  constraint.eigenvalue: -0.3403
  constraint.phase_velocity: -3.02145
  constraint.torque_q31: -0.940453
  constraint.torque_q32: -0.946581
  constraint.torque_q41: -0.984397
  constraint.torque_q42: -0.932512
  constraint.normal_force: -0.390086
  constraint.friction+: 4.45663e-07
  constraint.friction-: -0.259294
  constraint.clearance: -9.75404e-11
  constraint.clearance_mid: -1.19472
  constraint.swing_descent: -4.27097
  constraint.touchdown_forward: -1.18167e-08
  constraint.impact_friction+: -0.83254
  constraint.impact_friction-: -0.328769
  constraint.liftoff: -0.279836
