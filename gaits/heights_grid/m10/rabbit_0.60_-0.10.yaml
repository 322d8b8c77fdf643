format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22622184222941999
  theta_minus: 0.55610091378643267
bezier:
  degree: 5
  coefficients:
    q31: [-0.26590807534953897, -0.038301261515901935, 0.092680728441884519, 0.15684827843119656, 0.36604008755474449, 0.51413765675126166]
    q32: [0.51413765675126166, 0.41582644196159546, -0.10007000714191676, -0.79721182855400874, -0.67459540015509534, -0.26590807534953897]
    q41: [0.14895244924560905, -0.019314800956416828, 0, 0, 2.8174016674453561e-16, 0.15350649707571307]
    q42: [0.15350649707571307, 0.55045426031995914, 1.8, 1.8, 1.2633430616609438, 0.14895244924560905]
properties:
  dtheta_plus: 1.2374549864500477
  step_length: 0.60000000000000009
  step_height: -0.10000000000000001
  step_duration: 0.68813940764852366
  speed: 0.87191634911636695
  max_abs_torque: 23.354378942326214
  min_normal_force_mg: 0.32234885220223042
  max_friction_ratio: 0.50002701683798423
  swing_clearance_mid: 0.2348237599370156
  cost_of_transport: 0.15695915926146409
  torque_cost: 101.78825622607229
  zero_dynamics_eigenvalue: 0.39179307978611766
  impact_friction_ratio: 0.34287493615459497
  liftoff_velocity: 0.71862430003741384
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 101.788
  max_constraint_violation: 8.74247e-06
  feasible: true
  evaluations: 613
  seconds: 0.145866
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: 7.10451e-07
  constraint.eigenvalue: -0.508207
  constraint.phase_velocity: -15.5751
  constraint.torque_q31: -0.994998
  constraint.torque_q32: -0.994437
  constraint.torque_q41: -0.999161
  constraint.torque_q42: -0.975759
  constraint.normal_force: -0.122349
  constraint.friction+: 8.74247e-06
  constraint.friction-: -0.322358
  constraint.torso: -0.942017
  constraint.clearance: 9.72439e-07
  constraint.corner_previous_front: -0.332454
  constraint.corner_current_front: -3.45647
  constraint.clearance_mid: -3.69648
  constraint.swing_descent: -3.05146
  constraint.impact_friction+: -0.79731
  constraint.impact_friction-: -0.148631
  constraint.liftoff: -0.305743
  constraint.speed_min: -1.90639
