format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22400709655343523
  theta_minus: 0.55846825199050831
bezier:
  degree: 5
  coefficients:
    q31: [-0.27791377567331493, -0.076077031804148348, 0.12358237725669506, 0.24222409289498995, 0.40183465002838159, 0.52674667559651756]
    q32: [0.52674667559651756, 0.44533858902217022, -0.019253261057760089, -0.65591441075627543, -0.61388846912563622, -0.27791377567331493]
    q41: [0.17671141172571331, 0.036775344096529411, 2.6135307466649844e-17, 0, 3.0814259233767475e-16, 0.13234120627393545]
    q42: [0.13234120627393545, 0.47160596263214571, 1.8, 1.7999999999999996, 1.2261212623382809, 0.17671141172571331]
properties:
  dtheta_plus: 1.2798263975551247
  step_length: 0.59999999999999987
  step_height: -0.10000000000000001
  step_duration: 0.66853272420903875
  speed: 0.89748785403119646
  max_abs_torque: 18.912430630005478
  min_normal_force_mg: 0.33146388038236824
  max_friction_ratio: 0.50002579912358858
  swing_clearance_mid: 0.23970323594642404
  cost_of_transport: 0.1351689195477267
  torque_cost: 92.497531925739167
  zero_dynamics_eigenvalue: 0.40025232794699972
  impact_friction_ratio: 0.39281661193058698
  liftoff_velocity: 0.71854016028894985
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 92.4976
  max_constraint_violation: 8.60323e-06
  feasible: true
  evaluations: 563
  seconds: 0.135714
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
  constraint.periodicity: 8.7502e-07
  constraint.eigenvalue: -0.499748
  constraint.phase_velocity: -17.4358
  constraint.torque_q31: -0.995305
  constraint.torque_q32: -0.994912
  constraint.torque_q41: -0.999001
  constraint.torque_q42: -0.984103
  constraint.normal_force: -0.131464
  constraint.friction+: 8.60323e-06
  constraint.friction-: -0.289019
  constraint.torso: -0.942585
  constraint.clearance: 9.50052e-07
  constraint.corner_previous_front: -0.393953
  constraint.corner_current_front: -3.32884
  constraint.clearance_mid: -3.79406
  constraint.swing_descent: -3.20121
  constraint.impact_friction+: -0.831002
  constraint.impact_friction-: -0.0997625
  constraint.liftoff: -0.312897
  constraint.speed_min: -1.99162
