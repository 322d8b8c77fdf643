format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37819423130930735
  theta_minus: 0.39337915714003902
bezier:
  degree: 5
  coefficients:
    q31: [-0.82024796477242357, -0.99597537590093776, -0.18890929620644839, 0.19374681607890232, -0.2248279633324477, 0.03809251056237567]
    q32: [0.03809251056237567, -0.057856502221776712, 0.47168901396827984, -0.011134887428596084, -1.2283301073597939, -0.82024796477242357]
    q41: [0.22859717469707003, 0.4738244508019378, 0, 5.3270431448414982e-21, 0.11373077657801237, 0.055063000926164264]
    q42: [0.055063000926164264, 0.093211692953252406, 0.76780108809854009, 0.82611973207513179, 1.1704816334465094, 0.22859717469707003]
properties:
  dtheta_plus: 0.88372613243998788
  step_length: 0.59999999999999998
  step_duration: 1.246070316786593
  speed: 0.48151375722302708
  max_abs_torque: 92.996018887899652
  min_normal_force_mg: 0.43603501684829471
  max_friction_ratio: 0.49999998193709044
  swing_clearance_mid: 0.12012651302550664
  cost_of_transport: 0.20116902710606199
  torque_cost: 1428.5326035192766
  zero_dynamics_eigenvalue: 0.50879644185842909
  impact_friction_ratio: 0.46894242835884115
  liftoff_velocity: 0.43120701663644589
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1428.53
  max_constraint_violation: 2.27818e-06
  feasible: true
  evaluations: 2295
  seconds: 0.371061
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -2.27818e-06
  constraint.eigenvalue: -0.391204
  constraint.phase_velocity: -1.8971
  constraint.torque_q31: -0.859446
  constraint.torque_q32: -0.615631
  constraint.torque_q41: -0.994896
  constraint.torque_q42: -0.992886
  constraint.normal_force: -0.236033
  constraint.friction+: 1.93008e-07
  constraint.friction-: -0.420303
  constraint.torso: -0.373054
  constraint.clearance: -4.42977e-09
  constraint.clearance_mid: -1.40253
  constraint.swing_descent: -1.9114
  constraint.impact_friction+: -0.877273
  constraint.impact_friction-: -0.0281193
  constraint.liftoff: -0.236848
  constraint.speed_min: -0.605069
