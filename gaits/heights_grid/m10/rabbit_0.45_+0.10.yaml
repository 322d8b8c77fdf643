format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34308995975654988
  theta_minus: 0.26662215206163109
bezier:
  degree: 5
  coefficients:
    q31: [-1.0618769152012622, -1.6418021158120231, -1.0768922852355343, 0.80799710271996772, 0.33645940331155466, -0.033849539172112586]
    q32: [-0.033849539172112586, -0.64487247186087404, 0.77648871670677522, -1.5, -1.5, -1.0618769152012622]
    q41: [0.94653057134488217, 1.0802190626424255, 3.0016316478017992e-21, 0, 0, 0.10990004292294495]
    q42: [0.10990004292294495, 0.2786834007758357, 1.7998738755196284, 0.88842713475886403, 1.8, 0.94653057134488217]
properties:
  dtheta_plus: 0.50079105072214047
  step_length: 0.44999999999999996
  step_height: 0.10000000000000001
  step_duration: 1.461112389381592
  speed: 0.30798452143059307
  max_abs_torque: 101.22325653062299
  min_normal_force_mg: 1.0320826816829318
  max_friction_ratio: 0.37850321062228992
  swing_clearance_mid: 0.14607437319344968
  cost_of_transport: 0.60251289459900947
  torque_cost: 6205.2917768640018
  zero_dynamics_eigenvalue: 0.53828559255707409
  impact_friction_ratio: 0.21132626803618529
  liftoff_velocity: 0.13406979320876028
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6205.29
  max_constraint_violation: 1.75914e-06
  feasible: true
  evaluations: 4913
  seconds: 1.18045
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.1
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
  constraint.periodicity: -1.75914e-06
  constraint.eigenvalue: -0.361714
  constraint.phase_velocity: -1.52445
  constraint.torque_q31: -0.870577
  constraint.torque_q32: -0.809631
  constraint.torque_q41: -0.544614
  constraint.torque_q42: -0.973122
  constraint.normal_force: -0.832082
  constraint.friction+: -0.324879
  constraint.friction-: -0.194445
  constraint.torso: -4.19664e-14
  constraint.clearance: -1.08524e-13
  constraint.corner_current_back: -2.56146
  constraint.corner_target_near: -3.05671
  constraint.clearance_mid: -1.92149
  constraint.swing_descent: -22.1262
  constraint.impact_friction+: -0.282436
  constraint.impact_friction-: -0.695956
  constraint.liftoff: -0.210103
  constraint.speed_min: -0.0267262
