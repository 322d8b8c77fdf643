format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14877784904798888
  theta_minus: 0.44851512570774849
bezier:
  degree: 5
  coefficients:
    q31: [-0.15468373776325517, 0.063353239131884453, 0.11260386670139882, 0.18361958854698013, 0.20042475472666169, 0.21445610640608459]
    q32: [0.21445610640608459, 0.10709176616160981, -0.33174872637477004, -0.75088246768306033, -0.43972609796992124, -0.15468373776325517]
    q41: [0.13800967408328485, -0.047752837341521165, 3.2186173634055354e-17, 4.5507969759283391e-17, 0.3173608150577038, 0.59431593525607995]
    q42: [0.59431593525607995, 0.99835791307041966, 1.8, 1.8, 0.97104182426995522, 0.13800967408328485]
properties:
  dtheta_plus: 1.0054697493717759
  step_length: 0.44999999999999996
  step_height: -0.10000000000000001
  step_duration: 0.60307342045073298
  speed: 0.74617780313327853
  max_abs_torque: 14.00705136287381
  min_normal_force_mg: 0.19258315775610096
  max_friction_ratio: 0.39516384964709289
  swing_clearance_mid: 0.22383007085969536
  cost_of_transport: 0.14675228625388012
  torque_cost: 74.527319499164449
  zero_dynamics_eigenvalue: 0.35841045941242738
  impact_friction_ratio: 0.25134716086377634
  liftoff_velocity: 0.76886691704939925
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 74.5271
  max_constraint_violation: 6.08812e-06
  feasible: true
  evaluations: 596
  seconds: 0.142754
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -5.53363e-06
  constraint.eigenvalue: -0.54159
  constraint.phase_velocity: -11.9598
  constraint.torque_q31: -0.998149
  constraint.torque_q32: -0.992
  constraint.torque_q41: -0.997706
  constraint.torque_q42: -0.99128
  constraint.normal_force: 6.08812e-06
  constraint.friction+: -0.0294637
  constraint.friction-: -0.157276
  constraint.torso: -0.894269
  constraint.clearance: -3.51545e-07
  constraint.corner_previous_front: -0.260172
  constraint.corner_current_front: -3.23911
  constraint.clearance_mid: -3.4766
  constraint.swing_descent: -5.0365
  constraint.impact_friction+: -0.728682
  constraint.impact_friction-: -0.241152
  constraint.liftoff: -0.377551
  constraint.speed_min: -1.48727
