format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26980534226163133
  theta_minus: 0.30322234161447426
bezier:
  degree: 5
  coefficients:
    q31: [-0.55462248010023352, -0.47693837681411722, -0.71371180715203764, 0.64723789620343775, 0.047237786431114287, 0.14866498290812127]
    q32: [0.14866498290812127, 0.10341645657498202, -0.97934404518033047, 0.8600988274039062, -0.86568587873640379, -0.55462248010023352]
    q41: [0.28093868382885456, 0.16598856334884521, 0, 2.0915361050076811e-17, 0, 0.020419125564356252]
    q42: [0.020419125564356252, 0.11271890732572117, 1.56873884374066, 0.24530944573080948, 1.2825366313955955, 0.28093868382885456]
properties:
  dtheta_plus: 0.82435089764022196
  step_length: 0.45000000000000007
  step_duration: 1.2266868442745358
  speed: 0.36684179185612009
  max_abs_torque: 61.309404635426453
  min_normal_force_mg: 0.43550457829384809
  max_friction_ratio: 0.49999984553628435
  swing_clearance_mid: 0.10129879983426127
  cost_of_transport: 0.1393581055618098
  torque_cost: 412.68394603948605
  zero_dynamics_eigenvalue: 0.64950315215901377
  impact_friction_ratio: 0.46556495241590973
  liftoff_velocity: 0.3850019448974103
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 412.683
  max_constraint_violation: 1.81688e-06
  feasible: true
  evaluations: 6141
  seconds: 1.48444
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -1.81688e-06
  constraint.eigenvalue: -0.250497
  constraint.phase_velocity: -1.76101
  constraint.torque_q31: -0.977968
  constraint.torque_q32: -0.832939
  constraint.torque_q41: -0.992205
  constraint.torque_q42: -0.957005
  constraint.normal_force: -0.235503
  constraint.friction+: 5.4097e-07
  constraint.friction-: -0.281054
  constraint.torso: -0.569159
  constraint.clearance: -1.45915e-08
  constraint.clearance_mid: -1.02598
  constraint.swing_descent: -2.67218
  constraint.impact_friction+: -0.875348
  constraint.impact_friction-: -0.0312176
  constraint.liftoff: -0.321459
  constraint.speed_min: -0.222833
