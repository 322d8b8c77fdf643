format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33932647352080469
  theta_minus: 0.50180748316877377
bezier:
  degree: 5
  coefficients:
    q31: [-0.64518593235026978, -0.72875963999918469, -0.014796894703539315, 0.011977318665980737, 0.063629253008442827, 0.27647596909863148]
    q32: [0.27647596909863148, 0.055182664458557212, 0.74033044502354473, -0.89664185843324307, -1.0273075974062655, -0.64518593235026978]
    q41: [0.17966851221757182, 0.24117704687636629, 0, 0, 1.1206317042941963e-14, 0.018612622698926152]
    q42: [0.018612622698926152, 0.27678873751112526, 0.1358062566643134, 1.7999999999999872, 1.2046265357951376, 0.17966851221757182]
properties:
  dtheta_plus: 0.93644210284859408
  step_length: 0.64999999999999991
  step_height: -0.050000000000000003
  step_duration: 1.0945660722389361
  speed: 0.59384263452495312
  max_abs_torque: 33.959236326839417
  min_normal_force_mg: 0.50700613347324386
  max_friction_ratio: 0.50000001234683422
  swing_clearance_mid: 0.1204741528578443
  cost_of_transport: 0.1428158621569745
  torque_cost: 457.35349945021972
  zero_dynamics_eigenvalue: 0.41861262656975745
  impact_friction_ratio: 0.45328023397162509
  liftoff_velocity: 0.51742843609150246
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 457.352
  max_constraint_violation: 2.48206e-06
  feasible: true
  evaluations: 954
  seconds: 0.231877
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.05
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
  constraint.periodicity: -2.48206e-06
  constraint.eigenvalue: -0.481387
  constraint.phase_velocity: -4.14589
  constraint.torque_q31: -0.948796
  constraint.torque_q32: -0.981449
  constraint.torque_q41: -0.998123
  constraint.torque_q42: -0.994869
  constraint.normal_force: -0.307005
  constraint.friction+: -6.8183e-08
  constraint.friction-: -0.362658
  constraint.torso: -0.542094
  constraint.clearance: -1.19758e-09
  constraint.corner_previous_front: -0.587091
  constraint.corner_current_front: -1.60655
  constraint.clearance_mid: -1.40948
  constraint.swing_descent: -2.00804
  constraint.impact_friction+: -0.868248
  constraint.impact_friction-: -0.0425524
  constraint.liftoff: -0.253255
  constraint.speed_min: -0.979492
