format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20555839591932384
  theta_minus: 0.65691213885424915
bezier:
  degree: 5
  coefficients:
    q31: [-0.22319426117348803, 0.0033187962579203922, 0.1162390122006034, 0.18778135533140078, 0.45119782286778654, 0.62477619829812014]
    q32: [0.62477619829812014, 0.47363428633640248, -0.11828223109096474, -0.83092742646789475, -0.6610607694886832, -0.22319426117348803]
    q41: [0.12766796863503194, -0.038066823044178744, 1.7440368679296641e-17, 1.9461569285946694e-16, 0.0077881516597606976, 0.1566681192389616]
    q42: [0.1566681192389616, 0.63828905486055754, 1.8, 1.8, 1.3377731790238752, 0.12766796863503194]
properties:
  dtheta_plus: 1.2542740245926356
  step_length: 0.65000000000000002
  step_height: -0.14999999999999999
  step_duration: 0.66259662493352889
  speed: 0.98098899925004512
  max_abs_torque: 33.868877765004854
  min_normal_force_mg: 0.1999995317733424
  max_friction_ratio: 0.50004936178968951
  swing_clearance_mid: 0.23955449358342745
  cost_of_transport: 0.1813300122291634
  torque_cost: 116.00570212966352
  zero_dynamics_eigenvalue: 0.32268191038334942
  impact_friction_ratio: 0.2993649602752616
  liftoff_velocity: 0.74102853446335892
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 116.006
  max_constraint_violation: 9.92608e-06
  feasible: true
  evaluations: 546
  seconds: 0.0879378
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: 6.82552e-07
  constraint.eigenvalue: -0.577318
  constraint.phase_velocity: -20.2555
  constraint.torque_q31: -0.993018
  constraint.torque_q32: -0.994417
  constraint.torque_q41: -0.999565
  constraint.torque_q42: -0.949018
  constraint.normal_force: 2.47056e-07
  constraint.friction+: 9.92608e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.915916
  constraint.clearance: 8.41902e-07
  constraint.corner_previous_front: -0.163498
  constraint.corner_current_front: -3.69237
  constraint.clearance_mid: -3.79109
  constraint.swing_descent: -3.54379
  constraint.impact_friction+: -0.765786
  constraint.impact_friction-: -0.192207
  constraint.liftoff: -0.272403
  constraint.speed_min: -2.26996
