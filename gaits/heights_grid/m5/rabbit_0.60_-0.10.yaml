format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22541785485174992
  theta_minus: 0.55699777592078159
bezier:
  degree: 5
  coefficients:
    q31: [-0.27248484423996339, -0.054377690168637555, 0.10644071851920803, 0.1931613083058854, 0.38068949667861973, 0.51678562872375433]
    q32: [0.51678562872375433, 0.42525315387805934, -0.06369457026352815, -0.7352948350062668, -0.64845638863774213, -0.27248484423996339]
    q41: [0.16089731095097415, 0.0024943133703673459, 0, 1.9325151982813428e-16, 0, 0.14718762656860171]
    q42: [0.14718762656860171, 0.52063255552835574, 1.8, 1.8, 1.2467834526444019, 0.16089731095097415]
properties:
  dtheta_plus: 1.258034906328245
  step_length: 0.59999999999999987
  step_height: -0.10000000000000001
  step_duration: 0.67740559259003563
  speed: 0.88573227998594117
  max_abs_torque: 21.302676398671608
  min_normal_force_mg: 0.32655773931766202
  max_friction_ratio: 0.5000263716546699
  swing_clearance_mid: 0.2371746908192241
  cost_of_transport: 0.14603871504464364
  torque_cost: 96.024127420964945
  zero_dynamics_eigenvalue: 0.39623510758761571
  impact_friction_ratio: 0.3638372623343184
  liftoff_velocity: 0.72144412136113156
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 96.0242
  max_constraint_violation: 8.65253e-06
  feasible: true
  evaluations: 579
  seconds: 0.136523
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
  constraint.periodicity: 7.67423e-07
  constraint.eigenvalue: -0.503765
  constraint.phase_velocity: -16.5709
  constraint.torque_q31: -0.995006
  constraint.torque_q32: -0.994669
  constraint.torque_q41: -0.999079
  constraint.torque_q42: -0.979831
  constraint.normal_force: -0.126558
  constraint.friction+: 8.65253e-06
  constraint.friction-: -0.322869
  constraint.torso: -0.944364
  constraint.clearance: 9.62017e-07
  constraint.corner_previous_front: -0.361714
  constraint.corner_current_front: -3.40028
  constraint.clearance_mid: -3.74349
  constraint.swing_descent: -3.11888
  constraint.impact_friction+: -0.811776
  constraint.impact_friction-: -0.127957
  constraint.liftoff: -0.310546
  constraint.speed_min: -1.95244
