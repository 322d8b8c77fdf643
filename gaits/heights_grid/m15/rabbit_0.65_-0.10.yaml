format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26875585584135214
  theta_minus: 0.57961547214995734
bezier:
  degree: 5
  coefficients:
    q31: [-0.34890576406777313, -0.17687918711212214, 0.045861184616234847, 0.11135180339387742, 0.31209502774221626, 0.5585076951153165]
    q32: [0.5585076951153165, 0.4765976016762577, -0.021191830137605158, -0.86643851014836137, -0.81391933865823252, -0.34890576406777313]
    q41: [0.14403594170376985, 0.0025591352015901792, 8.9298643720268204e-17, 5.2253325118109324e-16, 0, 0.025951679320209559]
    q42: [0.025951679320209559, 0.29922843349240569, 1.8, 1.8, 1.3395791240124819, 0.14403594170376985]
properties:
  dtheta_plus: 1.1103144936787093
  step_length: 0.65000000000000013
  step_height: -0.10000000000000001
  step_duration: 0.86287962569066079
  speed: 0.75329163031254931
  max_abs_torque: 25.801509069276971
  min_normal_force_mg: 0.43947363349607044
  max_friction_ratio: 0.5000179351483911
  swing_clearance_mid: 0.23502280248748902
  cost_of_transport: 0.17595138752668199
  torque_cost: 169.13536147897759
  zero_dynamics_eigenvalue: 0.36714569549081894
  impact_friction_ratio: 0.36831147949816334
  liftoff_velocity: 0.62167264490158514
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 169.136
  max_constraint_violation: 7.91796e-06
  feasible: true
  evaluations: 615
  seconds: 0.0982607
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: 6.61989e-07
  constraint.eigenvalue: -0.532854
  constraint.phase_velocity: -9.32033
  constraint.torque_q31: -0.983964
  constraint.torque_q32: -0.992276
  constraint.torque_q41: -0.99862
  constraint.torque_q42: -0.970413
  constraint.normal_force: -0.239474
  constraint.friction+: 7.91796e-06
  constraint.friction-: -0.389561
  constraint.torso: -0.861488
  constraint.reach: -0.4
  constraint.clearance: 1.17237e-06
  constraint.corner_previous_front: -0.453477
  constraint.corner_current_front: -3.44221
  constraint.clearance_mid: -3.70046
  constraint.swing_descent: -2.56507
  constraint.impact_friction+: -0.814803
  constraint.impact_friction-: -0.123573
  constraint.liftoff: -0.260162
  constraint.speed_min: -1.51097
