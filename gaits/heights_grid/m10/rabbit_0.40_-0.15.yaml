format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10876271047575553
  theta_minus: 0.45303391822633227
bezier:
  degree: 5
  coefficients:
    q31: [-0.071511933232499811, 0.14854493482409503, -0.038129822288030933, 0.21576014277471528, 0.11596407828210498, 0.091209601173573726]
    q32: [0.091209601173573726, -0.016673981277177896, -0.77247616892199644, -0.54003087298237995, -0.34239978177067332, -0.071511933232499811]
    q41: [0.12725732674434687, -0.11441631908561015, 3.6332154783493128e-18, 0.20657748640477189, 0.63219906074336174, 0.92540751533637533]
    q42: [0.92540751533637533, 1.2863100711813464, 1.8, 1.8, 1.0045048806856072, 0.12725732674434687]
properties:
  dtheta_plus: 0.78068893805023531
  step_length: 0.39999999999999997
  step_height: -0.14999999999999999
  step_duration: 0.63576090595769807
  speed: 0.6291673430241006
  max_abs_torque: 19.34754227191118
  min_normal_force_mg: 0.19785670917306591
  max_friction_ratio: 0.25144976261194318
  swing_clearance_mid: 0.22630111702323485
  cost_of_transport: 0.2653709349510357
  torque_cost: 187.7585868268113
  zero_dynamics_eigenvalue: 0.27899514857801705
  impact_friction_ratio: 0.1764617124639013
  liftoff_velocity: 0.69926851647590516
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 187.759
  max_constraint_violation: 1.80986e-06
  feasible: true
  evaluations: 750
  seconds: 0.175686
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: 2.94591e-07
  constraint.eigenvalue: -0.621005
  constraint.phase_velocity: -6.6811
  constraint.torque_q31: -0.997082
  constraint.torque_q32: -0.988455
  constraint.torque_q41: -0.98911
  constraint.torque_q42: -0.983363
  constraint.normal_force: 1.80986e-06
  constraint.friction+: -0.0830498
  constraint.friction-: -0.110479
  constraint.torso: -0.831868
  constraint.clearance: -1.34795e-09
  constraint.corner_previous_front: -0.100683
  constraint.corner_current_front: -3.5378
  constraint.clearance_mid: -3.52602
  constraint.swing_descent: -6.92977
  constraint.impact_friction+: -0.666169
  constraint.impact_friction-: -0.318616
  constraint.liftoff: -0.337363
  constraint.speed_min: -1.09722
