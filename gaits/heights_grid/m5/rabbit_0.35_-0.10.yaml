format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11432890687242306
  theta_minus: 0.35746403922094921
bezier:
  degree: 5
  coefficients:
    q31: [-0.085053720536313576, 0.10000443898672337, 0.047519619096367066, 0.24532521190165951, 0.11441644828053442, 0.0599191191551251]
    q32: [0.0599191191551251, -0.080072127985487906, -0.57841866334746939, -0.59832416155092316, -0.30916215114786905, -0.085053720536313576]
    q41: [0.12604307329078102, -0.068524236954035589, 0, 1.8143029681897193e-17, 0.46211624508437898, 0.77968328609464832]
    q42: [0.77968328609464832, 1.1900728906509463, 1.8, 1.8, 0.83877594735586902, 0.12604307329078102]
properties:
  dtheta_plus: 0.75241995665587857
  step_length: 0.34999999999999998
  step_height: -0.10000000000000001
  step_duration: 0.60461675497037104
  speed: 0.57887909510074953
  max_abs_torque: 18.391469561493253
  min_normal_force_mg: 0.20000037430208051
  max_friction_ratio: 0.2898421670609731
  swing_clearance_mid: 0.2195926116460383
  cost_of_transport: 0.17805885718494918
  torque_cost: 94.196628626172142
  zero_dynamics_eigenvalue: 0.35001234864328118
  impact_friction_ratio: 0.19654052081184928
  liftoff_velocity: 0.72159978462442709
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 94.1957
  max_constraint_violation: 8.23929e-06
  feasible: true
  evaluations: 851
  seconds: 0.203341
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -8.23929e-06
  constraint.eigenvalue: -0.549988
  constraint.phase_velocity: -6.55196
  constraint.torque_q31: -0.999237
  constraint.torque_q32: -0.996362
  constraint.torque_q41: -0.984967
  constraint.torque_q42: -0.996039
  constraint.normal_force: 2.77251e-06
  constraint.friction+: -0.0593251
  constraint.friction-: -0.140672
  constraint.torso: -0.846172
  constraint.clearance: -3.99522e-07
  constraint.corner_previous_front: -0.274787
  constraint.corner_current_front: -2.93928
  constraint.clearance_mid: -3.39185
  constraint.swing_descent: -6.89988
  constraint.impact_friction+: -0.683465
  constraint.impact_friction-: -0.297763
  constraint.liftoff: -0.44069
  constraint.speed_min: -0.929611
