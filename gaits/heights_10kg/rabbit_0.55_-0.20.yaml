format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12525447655124047
  theta_minus: 0.6502223312553953
bezier:
  degree: 5
  coefficients:
    q31: [-0.077065414518051628, 0.15580466451405306, 0.057665683641231265, 0.35568873120052724, 0.3277429709559237, 0.3868558126516235]
    q32: [0.3868558126516235, 0.30945158530933936, -0.4878009768343205, -0.43890136296834753, -0.40050131934510308, -0.077065414518051628]
    q41: [0.13097927829961764, -0.081656657778798103, 0, 0.18424691278863248, 0.53300254816202242, 0.75409043957353894]
    q42: [0.75409043957353894, 1.0587153198411212, 1.8, 1.8, 1.2461269161972881, 0.13097927829961764]
properties:
  dtheta_plus: 1.0801699622352183
  step_length: 0.54999999999999993
  step_height: -0.20000000000000001
  step_duration: 0.60407269888622095
  speed: 0.91048643816229513
  max_abs_torque: 38.573629296640576
  min_normal_force_mg: 0.198822274288038
  max_friction_ratio: 0.33694493046906149
  swing_clearance_mid: 0.24196966503027095
  cost_of_transport: 0.25128883622297771
  torque_cost: 201.94008401448721
  zero_dynamics_eigenvalue: 0.26921652061553086
  impact_friction_ratio: 0.21682376653612076
  liftoff_velocity: 0.71929325732136651
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 201.94
  max_constraint_violation: 6.46679e-06
  feasible: true
  evaluations: 648
  seconds: 0.125433
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -6.46679e-06
  constraint.eigenvalue: -0.630783
  constraint.phase_velocity: -17.2052
  constraint.torque_q31: -0.99492
  constraint.torque_q32: -0.987968
  constraint.torque_q41: -0.991754
  constraint.torque_q42: -0.93387
  constraint.normal_force: 4.27917e-06
  constraint.friction+: -0.0699449
  constraint.friction-: -0.111622
  constraint.torso: -0.810535
  constraint.clearance: -4.31449e-08
  constraint.corner_previous_front: -0.0142655
  constraint.corner_current_front: -3.84802
  constraint.clearance_mid: -3.83939
  constraint.swing_descent: -5.44194
  constraint.impact_friction+: -0.700546
  constraint.impact_friction-: -0.276746
  constraint.liftoff: -0.259163
