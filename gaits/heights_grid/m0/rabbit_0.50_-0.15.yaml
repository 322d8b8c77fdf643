format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1286131138826892
  theta_minus: 0.55514981322746382
bezier:
  degree: 5
  coefficients:
    q31: [-0.049966728110716063, 0.15916299016611732, 0.20522956693761055, 0.44090445935738659, 0.35133135884882882, 0.36938481385932725]
    q32: [0.36938481385932725, 0.28617210995752879, -0.22388176299706652, -0.41394783076668779, -0.30109166381384572, -0.049966728110716063]
    q41: [0.14891778296024633, -0.021801015716398031, 5.8375940256787663e-17, 0.020369640880862044, 0.43134036508170054, 0.67774055324046578]
    q42: [0.67774055324046578, 1.0111547067761117, 1.8, 1.8, 1.0600708212430536, 0.14891778296024633]
properties:
  dtheta_plus: 1.0842381602026232
  step_length: 0.5
  step_height: -0.14999999999999999
  step_duration: 0.58237111177856149
  speed: 0.85855906978799124
  max_abs_torque: 22.126261339643214
  min_normal_force_mg: 0.1954070095084216
  max_friction_ratio: 0.44232422442180991
  swing_clearance_mid: 0.23995534234360227
  cost_of_transport: 0.17207298045652406
  torque_cost: 111.24999567932583
  zero_dynamics_eigenvalue: 0.31147691506687175
  impact_friction_ratio: 0.25945290631504886
  liftoff_velocity: 0.75378395315118629
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 111.25
  max_constraint_violation: 5.42739e-06
  feasible: true
  evaluations: 614
  seconds: 0.100181
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.15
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
  constraint.periodicity: -5.42739e-06
  constraint.eigenvalue: -0.588523
  constraint.phase_velocity: -17.1557
  constraint.torque_q31: -0.997595
  constraint.torque_q32: -0.996113
  constraint.torque_q41: -0.988141
  constraint.torque_q42: -0.978241
  constraint.normal_force: 2.62131e-06
  constraint.friction+: -0.0211297
  constraint.friction-: -0.134103
  constraint.torso: -0.744825
  constraint.reach: -0.4
  constraint.clearance: -6.06774e-08
  constraint.corner_previous_front: -0.128382
  constraint.corner_current_front: -3.39883
  constraint.clearance_mid: -3.79911
  constraint.swing_descent: -5.41555
  constraint.impact_friction+: -0.735113
  constraint.impact_friction-: -0.232838
  constraint.liftoff: -0.316715
  constraint.speed_min: -1.86188
