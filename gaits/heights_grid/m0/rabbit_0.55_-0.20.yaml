format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11081308999546842
  theta_minus: 0.66187081332675068
bezier:
  degree: 5
  coefficients:
    q31: [0.0083780375589505296, 0.23019852249928574, 0.28387847323559157, 0.49676008191430082, 0.45934573562347525, 0.50787264032777613]
    q32: [0.50787264032777613, 0.46796597430277703, -0.10624209608092389, -0.27249553911136271, -0.25371206480178798, 0.0083780375589505296]
    q41: [0.15446866371193194, -0.0086219763931562887, 0, 0.17694453540111371, 0.49745475173506964, 0.70084726481871895]
    q42: [0.70084726481871895, 0.95825181772209089, 1.8, 1.8, 1.1847793139304783, 0.15446866371193194]
properties:
  dtheta_plus: 1.2033015916177816
  step_length: 0.55000000000000027
  step_height: -0.20000000000000001
  step_duration: 0.559600307750167
  speed: 0.98284434869458148
  max_abs_torque: 32.820120099246637
  min_normal_force_mg: 0.19887166650797608
  max_friction_ratio: 0.34244864012722265
  swing_clearance_mid: 0.25138042441489672
  cost_of_transport: 0.20943132787605814
  torque_cost: 164.02674282025436
  zero_dynamics_eigenvalue: 0.28603321149450039
  impact_friction_ratio: 0.24798265722278884
  liftoff_velocity: 0.73276940910966104
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 164.027
  max_constraint_violation: 5.13808e-06
  feasible: true
  evaluations: 563
  seconds: 0.133174
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.2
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
  constraint.periodicity: -5.13808e-06
  constraint.eigenvalue: -0.613967
  constraint.phase_velocity: -23.4876
  constraint.torque_q31: -0.995797
  constraint.torque_q32: -0.993451
  constraint.torque_q41: -0.994322
  constraint.torque_q42: -0.952126
  constraint.normal_force: 2.87456e-06
  constraint.friction+: -0.0352794
  constraint.friction-: -0.120813
  constraint.torso: -0.666057
  constraint.clearance: -4.68579e-08
  constraint.corner_previous_front: -0.043254
  constraint.corner_current_front: -3.61905
  constraint.clearance_mid: -4.02761
  constraint.swing_descent: -5.66887
  constraint.impact_friction+: -0.725993
  constraint.impact_friction-: -0.244608
  constraint.liftoff: -0.264157
  constraint.speed_min: -2.27616
