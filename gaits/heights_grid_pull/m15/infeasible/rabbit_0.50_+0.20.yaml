format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.5529764700970291
  theta_minus: 0.19845459971253138
bezier:
  degree: 5
  coefficients:
    q31: [-1.264941451920002, -2.938111629101253, -0.31404820688241902, -1.4196545337437509, 0.64822077129968114, -0.15325883871862733]
    q32: [-0.15325883871862733, -1.8288560565854268, 1.4999999999981777, -1.5, -1.5, -1.264941451920002]
    q41: [1.2000012, 1.9268125900943112, 1.7615128106163169e-12, 1.7999999998728566, 1.9881804536048264e-12, 0.47949811321637159]
    q42: [0.47949811321637159, 1.382144729873009, 1.8, 1.8, 1.7999999999996463, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.49999999999999978
  step_height: 0.20000000000000001
  step_duration: 751431.06980956288
  speed: 6.6539702720399362e-07
  max_abs_torque: 81.959177768910493
  min_normal_force_mg: 0.95257351833933723
  max_friction_ratio: 0.35584668910987721
  swing_clearance_mid: 0.25877458313754231
  cost_of_transport: 1.0332952909091195
  torque_cost: 7485418520.8587074
  zero_dynamics_eigenvalue: 0.37049248649035338
  impact_friction_ratio: 0.16090951508605764
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 69731.3
  max_constraint_violation: 9.97612
  feasible: false
  evaluations: 221
  seconds: 0.102075
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.5
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -0.764084
  constraint.eigenvalue: -0.529508
  constraint.phase_velocity: -4.65157
  constraint.torque_q31: 9.97612
  constraint.torque_q32: 4.72424
  constraint.torque_q41: 1.83112
  constraint.torque_q42: -0.677527
  constraint.normal_force: 0.653825
  constraint.friction+: 1.98532
  constraint.friction-: 0.344678
  constraint.torso: 0.18464
  constraint.contact_pull: 3.99241
  constraint.reach: 0.00623977
  constraint.clearance: 0.103946
  constraint.corner_current_back: -3.92425
  constraint.corner_target_near: -2.11128
  constraint.clearance_mid: -4.17549
  constraint.swing_descent: -26.1077
  constraint.touchdown_forward: -12.4347
  constraint.impact_friction+: -0.334784
  constraint.impact_friction-: -0.652516
  constraint.liftoff: -0.112323
  constraint.speed_min: -1.30926
