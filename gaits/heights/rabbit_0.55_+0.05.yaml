format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37883208764893378
  theta_minus: 0.34475588249810529
bezier:
  degree: 5
  coefficients:
    q31: [-1.1555080688353647, -1.496247299026477, -0.83615135172905297, 0.76995197931580728, -0.076903956894622691, -0.12503588727860243]
    q32: [-0.12503588727860243, -0.44713423333811497, -0.82279241131729053, -0.40536650777454231, -1.4999999999973948, -1.1555080688353647]
    q41: [0.66400177020115014, 0.88175607215872143, 1.6088326005813166e-20, 3.9699788028687231e-12, 5.6898244235575326e-14, 0.050233347381703673]
    q42: [0.050233347381703673, 0.20370323065670809, 1.8, 1.8, 1.7999999999942955, 0.66400177020115014]
properties:
  dtheta_plus: 0.80184839828421028
  step_length: 0.54999999999999993
  step_height: 0.050000000000000003
  step_duration: 1.2355433865893857
  speed: 0.44514826915000449
  max_abs_torque: 45.470428578982229
  min_normal_force_mg: 0.51261957786620094
  max_friction_ratio: 0.55095571096077722
  swing_clearance_mid: 0.21457908659935349
  cost_of_transport: 0.2575976612471309
  torque_cost: 1277.6606304153754
  zero_dynamics_eigenvalue: 0.43299122353170699
  impact_friction_ratio: 0.30764840596586057
  liftoff_velocity: 0.28268939602429033
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1277.65
  max_constraint_violation: 7.3541e-06
  feasible: true
  evaluations: 649
  seconds: 0.105453
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.05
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
  constraint.periodicity: -7.3541e-06
  constraint.eigenvalue: -0.467009
  constraint.phase_velocity: -2.87181
  constraint.torque_q31: -0.908946
  constraint.torque_q32: -0.977084
  constraint.torque_q41: -0.949759
  constraint.torque_q42: -0.987576
  constraint.normal_force: -0.312618
  constraint.friction+: -0.02514
  constraint.friction-: -0.411829
  constraint.clearance: -1.52473e-06
  constraint.corner_current_back: -4.1878
  constraint.corner_target_near: -3.07923e-07
  constraint.clearance_mid: -3.29158
  constraint.swing_descent: -10.1661
  constraint.impact_friction+: -0.867522
  constraint.impact_friction-: -0.279427
  constraint.liftoff: -0.228422
