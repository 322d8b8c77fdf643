format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14506933737708497
  theta_minus: 0.59709531703226926
bezier:
  degree: 5
  coefficients:
    q31: [-0.091545639538631457, 0.1241694783519755, 0.23071055510201183, 0.40468154306204018, 0.41356618881121793, 0.46605848968239916]
    q32: [0.46605848968239916, 0.37796687194008088, -0.10627885777282507, -0.50213763545862278, -0.36829299518669528, -0.091545639538631457]
    q41: [0.15082287951874698, -0.0030720566653224535, 0, 0, 0.29791849554763777, 0.51994392989539417]
    q42: [0.51994392989539417, 0.8807878975786585, 1.8, 1.8, 1.1171775040120762, 0.15082287951874698]
properties:
  dtheta_plus: 1.2045285562318153
  step_length: 0.55000000000000004
  step_height: -0.14999999999999999
  step_duration: 0.58144049732674852
  speed: 0.94592654369397999
  max_abs_torque: 24.816392332100904
  min_normal_force_mg: 0.19613822723876348
  max_friction_ratio: 0.47420094069322249
  swing_clearance_mid: 0.24207433528823585
  cost_of_transport: 0.15625504486963129
  torque_cost: 94.10037185931904
  zero_dynamics_eigenvalue: 0.32027286279729278
  impact_friction_ratio: 0.2866992506034573
  liftoff_velocity: 0.78491658579066592
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 94.1002
  max_constraint_violation: 8.54913e-06
  feasible: true
  evaluations: 461
  seconds: 0.109374
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.15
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
  constraint.periodicity: -8.54913e-06
  constraint.eigenvalue: -0.579727
  constraint.phase_velocity: -21.2364
  constraint.torque_q31: -0.9977
  constraint.torque_q32: -0.997474
  constraint.torque_q41: -0.998273
  constraint.torque_q42: -0.972629
  constraint.normal_force: 6.15407e-06
  constraint.friction+: -0.00614675
  constraint.friction-: -0.148862
  constraint.torso: -0.785108
  constraint.clearance: -4.4994e-07
  constraint.corner_previous_front: -0.138504
  constraint.corner_current_front: -3.47421
  constraint.clearance_mid: -3.84149
  constraint.swing_descent: -4.83915
  constraint.impact_friction+: -0.756233
  constraint.impact_friction-: -0.20504
  constraint.liftoff: -0.312961
  constraint.speed_min: -2.15311
