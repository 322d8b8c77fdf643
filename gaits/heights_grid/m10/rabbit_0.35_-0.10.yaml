format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11348059416259274
  theta_minus: 0.35815197254129166
bezier:
  degree: 5
  coefficients:
    q31: [-0.088569992380488988, 0.094571289359085292, 0.0057395697859669607, 0.22423423334497905, 0.10556127408897405, 0.053607761372054891]
    q32: [0.053607761372054891, -0.093795501719281749, -0.6527447504551771, -0.62114484402874659, -0.32603462832880836, -0.088569992380488988]
    q41: [0.11752774808166888, -0.074124014674584016, 0, 0, 0.45626721256876207, 0.77643737398434998]
    q42: [0.77643737398434998, 1.2009772760222037, 1.8, 1.8, 0.85650632419909212, 0.11752774808166888]
properties:
  dtheta_plus: 0.74333996009656089
  step_length: 0.35000000000000003
  step_height: -0.10000000000000001
  step_duration: 0.6070562088616368
  speed: 0.5765528708722486
  max_abs_torque: 20.027297543872969
  min_normal_force_mg: 0.20000068146727956
  max_friction_ratio: 0.26357714100487251
  swing_clearance_mid: 0.21923164378857637
  cost_of_transport: 0.19691230612484398
  torque_cost: 109.4479598498679
  zero_dynamics_eigenvalue: 0.35406878670843278
  impact_friction_ratio: 0.185060760645957
  liftoff_velocity: 0.72393337249327061
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 109.447
  max_constraint_violation: 9.01973e-06
  feasible: true
  evaluations: 850
  seconds: 0.200903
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
  constraint.periodicity: -9.01973e-06
  constraint.eigenvalue: -0.545931
  constraint.phase_velocity: -6.2027
  constraint.torque_q31: -0.999169
  constraint.torque_q32: -0.995194
  constraint.torque_q41: -0.982174
  constraint.torque_q42: -0.995455
  constraint.normal_force: 3.47388e-06
  constraint.friction+: -0.0609697
  constraint.friction-: -0.139027
  constraint.torso: -0.860543
  constraint.clearance: -4.16018e-07
  constraint.corner_previous_front: -0.249973
  constraint.corner_current_front: -3.02711
  constraint.clearance_mid: -3.38463
  constraint.swing_descent: -6.83951
  constraint.impact_friction+: -0.673623
  constraint.impact_friction-: -0.309681
  constraint.liftoff: -0.441267
  constraint.speed_min: -0.921858
