format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16858028147281434
  theta_minus: 0.48935872659266988
bezier:
  degree: 5
  coefficients:
    q31: [-0.16658047219870012, 0.062441323635163554, 0.062610209469189257, 0.1195223650679611, 0.25672325885259428, 0.31933708726240312]
    q32: [0.31933708726240312, 0.19344147191456082, -0.36087973912358778, -0.86822795136798436, -0.53573597867508704, -0.16658047219870012]
    q41: [0.11906865259292027, -0.067777585329447443, 3.3265715820019171e-18, 5.9510163673414795e-17, 0.20486707569279899, 0.46311154980168223]
    q42: [0.46311154980168223, 0.91827184863451095, 1.8, 1.8, 1.1142854403816786, 0.11906865259292027]
properties:
  dtheta_plus: 1.0769980695955101
  step_length: 0.5
  step_height: -0.10000000000000001
  step_duration: 0.62424804516276489
  speed: 0.80096366159966303
  max_abs_torque: 24.137417287527541
  min_normal_force_mg: 0.19925008320177182
  max_friction_ratio: 0.3679713359575732
  swing_clearance_mid: 0.22514900578159955
  cost_of_transport: 0.17975021853214107
  torque_cost: 100.6952368173916
  zero_dynamics_eigenvalue: 0.37384338697060199
  impact_friction_ratio: 0.24702039019623509
  liftoff_velocity: 0.77462037857380295
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 100.695
  max_constraint_violation: 5.61582e-06
  feasible: true
  evaluations: 630
  seconds: 0.101544
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -4.3804e-06
  constraint.eigenvalue: -0.526157
  constraint.phase_velocity: -12.9217
  constraint.torque_q31: -0.997731
  constraint.torque_q32: -0.989993
  constraint.torque_q41: -0.998473
  constraint.torque_q42: -0.974106
  constraint.normal_force: 5.61582e-06
  constraint.friction+: -0.0317366
  constraint.friction-: -0.162582
  constraint.torso: -0.897443
  constraint.clearance: 9.00467e-08
  constraint.corner_previous_front: -0.218874
  constraint.corner_current_front: -3.47571
  constraint.clearance_mid: -3.50298
  constraint.swing_descent: -4.10428
  constraint.impact_friction+: -0.725222
  constraint.impact_friction-: -0.245597
  constraint.liftoff: -0.351656
  constraint.speed_min: -1.66989
