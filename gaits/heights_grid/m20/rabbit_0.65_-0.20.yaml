format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1557752675404242
  theta_minus: 0.72892556859756419
bezier:
  degree: 5
  coefficients:
    q31: [-0.11063338350044077, 0.11425052596880125, 0.10613397050766829, 0.35807776371655942, 0.52438682033887574, 0.66938653364744316]
    q32: [0.66938653364744316, 0.5448948325594174, -0.22059511389388406, -0.59273402624072713, -0.50985581370517696, -0.11063338350044077]
    q41: [0.11011111653072546, -0.047791630267829774, 1.2918417115930555e-17, 1.2505988832978555e-16, 0.16548802035717033, 0.31947295451093433]
    q42: [0.31947295451093433, 0.73404232878418463, 1.8, 1.8, 1.4094781708948863, 0.11011111653072546]
properties:
  dtheta_plus: 1.3150463709624172
  step_length: 0.64999999999999991
  step_height: -0.20000000000000001
  step_duration: 0.58503371867179421
  speed: 1.1110470717409231
  max_abs_torque: 45.721684544225241
  min_normal_force_mg: 0.19697696063404271
  max_friction_ratio: 0.41595202789527541
  swing_clearance_mid: 0.25122154508412531
  cost_of_transport: 0.22762909111577717
  torque_cost: 165.24904367477356
  zero_dynamics_eigenvalue: 0.30436971119014722
  impact_friction_ratio: 0.24556085777807835
  liftoff_velocity: 0.77965156985769712
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 165.249
  max_constraint_violation: 7.4028e-06
  feasible: true
  evaluations: 563
  seconds: 0.0922999
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -5.53024e-06
  constraint.eigenvalue: -0.59563
  constraint.phase_velocity: -27.544
  constraint.torque_q31: -0.992665
  constraint.torque_q32: -0.995015
  constraint.torque_q41: -0.995379
  constraint.torque_q42: -0.90709
  constraint.normal_force: 7.4028e-06
  constraint.friction+: -0.0385917
  constraint.friction-: -0.142308
  constraint.torso: -0.833004
  constraint.reach: -0.4
  constraint.clearance: -2.23742e-07
  constraint.corner_previous_front: -0.0471613
  constraint.corner_current_front: -3.92748
  constraint.clearance_mid: -4.02443
  constraint.swing_descent: -4.20076
  constraint.impact_friction+: -0.72405
  constraint.impact_friction-: -0.247098
  constraint.liftoff: -0.264416
  constraint.speed_min: -2.7035
