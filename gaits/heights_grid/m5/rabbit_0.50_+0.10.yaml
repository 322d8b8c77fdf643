format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35837838459271348
  theta_minus: 0.32267438688604988
bezier:
  degree: 5
  coefficients:
    q31: [-0.9435329001352144, -2.0801549145291354, -0.36403451015017663, 0.51156482392980274, 1.0170024253567416, 0.19678098671552996]
    q32: [0.19678098671552996, -1.0092437742845388, 0.34093829812055565, -0.88485531597319578, -1.4996429131220614, -0.9435329001352144]
    q41: [0.99621455668171299, 1.0624825229588926, 4.0502371015944406e-22, 1.0061882856171291e-16, 1.0090767871396771e-17, 0.077692325937750897]
    q42: [0.077692325937750897, 0.22230094425357394, 1.7943788511769263, 1.7103871425491297, 1.8, 0.99621455668171299]
properties:
  dtheta_plus: 0.4054420722174697
  step_length: 0.50000000000000011
  step_height: 0.10000000000000001
  step_duration: 1.4550605478236558
  speed: 0.34362831206430111
  max_abs_torque: 85.562340303724596
  min_normal_force_mg: 0.92729176412069481
  max_friction_ratio: 0.25343776581461713
  swing_clearance_mid: 0.20364642498162527
  cost_of_transport: 0.74147475409335462
  torque_cost: 6004.4346893839056
  zero_dynamics_eigenvalue: 0.55054979372565116
  impact_friction_ratio: 0.40286691483487092
  liftoff_velocity: 0.15095005340107071
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6004.4
  max_constraint_violation: 8.85346e-06
  feasible: true
  evaluations: 2616
  seconds: 0.627242
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -8.85346e-06
  constraint.eigenvalue: -0.34945
  constraint.phase_velocity: -2.60319
  constraint.torque_q31: -0.674622
  constraint.torque_q32: -0.90892
  constraint.torque_q41: -0.863027
  constraint.torque_q42: -0.977879
  constraint.normal_force: -0.727291
  constraint.friction+: -0.451386
  constraint.friction-: -0.283167
  constraint.torso: 3.67038e-06
  constraint.clearance: -4.42035e-07
  constraint.corner_current_back: -3.85516
  constraint.corner_target_near: -4.36536
  constraint.clearance_mid: -3.07293
  constraint.swing_descent: -31.5767
  constraint.impact_friction+: -0.0900965
  constraint.impact_friction-: -0.83746
  constraint.liftoff: -0.293222
  constraint.speed_min: -0.146249
