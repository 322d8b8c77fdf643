format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12110448722993343
  theta_minus: 0.26771731691583406
bezier:
  degree: 5
  coefficients:
    q31: [-0.14703662513340446, 0.0498132512747958, 0.069796950027580434, 0.045669032309025193, 0.08660151510582545, 0.035147562306204833]
    q32: [0.035147562306204833, -0.10394902390005495, -0.48902372818846013, -0.81272843571014108, -0.41032769307246519, -0.14703662513340446]
    q41: [0.13965070294657714, -0.069744391631700431, 0, 7.5832450620784202e-19, 0.23296039620116291, 0.55292593635889364]
    q42: [0.55292593635889364, 0.98448131610710599, 1.8, 1.7001842818382764, 0.83828329634521681, 0.13965070294657714]
properties:
  dtheta_plus: 0.75933949832091518
  step_length: 0.30000000000000004
  step_height: -0.050000000000000003
  step_duration: 0.56702859637317238
  speed: 0.52907384551477599
  max_abs_torque: 14.085395619895042
  min_normal_force_mg: 0.19476490907100938
  max_friction_ratio: 0.31049578846759873
  swing_clearance_mid: 0.19867183207274031
  cost_of_transport: 0.14624563085343423
  torque_cost: 62.47635822094729
  zero_dynamics_eigenvalue: 0.4699521573904844
  impact_friction_ratio: 0.19955845559438701
  liftoff_velocity: 0.69738893722212525
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.3 m, height -0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 62.4764
  max_constraint_violation: 5.99785e-06
  feasible: true
  evaluations: 1122
  seconds: 0.269547
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 2.29933e-07
  constraint.eigenvalue: -0.430048
  constraint.phase_velocity: -5.45907
  constraint.torque_q31: -0.999231
  constraint.torque_q32: -0.991182
  constraint.torque_q41: -0.998926
  constraint.torque_q42: -0.996911
  constraint.normal_force: 5.99785e-06
  constraint.friction+: -0.0410793
  constraint.friction-: -0.156837
  constraint.torso: -0.921488
  constraint.clearance: -2.20562e-08
  constraint.corner_previous_front: -0.568627
  constraint.corner_current_front: -2.58232
  constraint.clearance_mid: -2.97344
  constraint.swing_descent: -6.40909
  constraint.impact_friction+: -0.686032
  constraint.impact_friction-: -0.294632
  constraint.liftoff: -0.525958
  constraint.speed_min: -0.763579
