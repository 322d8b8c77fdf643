format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13409912743811442
  theta_minus: 0.69529859199401844
bezier:
  degree: 5
  coefficients:
    q31: [-0.071665924912397788, 0.15525134224357923, 0.14045506527335341, 0.45530574222406101, 0.45505344557889038, 0.5461195599705525]
    q32: [0.5461195599705525, 0.46942757773207106, -0.24632246070440741, -0.41151090469759871, -0.40028673278514876, -0.071665924912397788]
    q41: [0.12647772783418662, -0.038712225776445369, 0, 0.033334926816839229, 0.36218709566369262, 0.54970219693255185]
    q42: [0.54970219693255185, 0.87259058872085127, 1.8, 1.8, 1.293513262571349, 0.12647772783418662]
properties:
  dtheta_plus: 1.2567491797775763
  step_length: 0.60000000000000009
  step_height: -0.20000000000000001
  step_duration: 0.57309787464434747
  speed: 1.0469415898154351
  max_abs_torque: 39.857561183758619
  min_normal_force_mg: 0.19667411771812518
  max_friction_ratio: 0.36582032593746128
  swing_clearance_mid: 0.25227111761964482
  cost_of_transport: 0.21893313006205481
  torque_cost: 167.82927500693694
  zero_dynamics_eigenvalue: 0.29728430900086816
  impact_friction_ratio: 0.24152294603494232
  liftoff_velocity: 0.76671003277016825
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 167.829
  max_constraint_violation: 8.76548e-06
  feasible: true
  evaluations: 562
  seconds: 0.0951988
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -8.76548e-06
  constraint.eigenvalue: -0.602716
  constraint.phase_velocity: -25.2559
  constraint.torque_q31: -0.995745
  constraint.torque_q32: -0.992467
  constraint.torque_q41: -0.988238
  constraint.torque_q42: -0.929394
  constraint.normal_force: 6.25056e-06
  constraint.friction+: -0.0407355
  constraint.friction-: -0.127962
  constraint.torso: -0.790547
  constraint.clearance: -3.46215e-07
  constraint.corner_previous_front: -0.0317229
  constraint.corner_current_front: -3.82159
  constraint.clearance_mid: -4.04542
  constraint.swing_descent: -4.87521
  constraint.impact_friction+: -0.720798
  constraint.impact_friction-: -0.251253
  constraint.liftoff: -0.268038
