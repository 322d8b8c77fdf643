format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16856741012047793
  theta_minus: 0.489495352161889
bezier:
  degree: 5
  coefficients:
    q31: [-0.17101484005277651, 0.058250744056774301, 0.081870640665408015, 0.1374977589805049, 0.26071403042917329, 0.31765383411948944]
    q32: [0.31765383411948944, 0.19796521137592663, -0.32072216221993455, -0.83975237986770046, -0.52319628522508854, -0.17101484005277651]
    q41: [0.12563774581639436, -0.060906072662254729, 0, 0, 0.20642399371372688, 0.46442592203659638]
    q42: [0.46442592203659638, 0.90711309721578171, 1.8, 1.8, 1.096176667171141, 0.12563774581639436]
properties:
  dtheta_plus: 1.0900068808105836
  step_length: 0.49999999999999994
  step_height: -0.10000000000000001
  step_duration: 0.61878837320111468
  speed: 0.80803069620297008
  max_abs_torque: 22.534887505826049
  min_normal_force_mg: 0.19435137722965412
  max_friction_ratio: 0.40713588121468364
  swing_clearance_mid: 0.22590739231482423
  cost_of_transport: 0.1673044077923205
  torque_cost: 91.165004109367203
  zero_dynamics_eigenvalue: 0.37403339718758088
  impact_friction_ratio: 0.25699807222911425
  liftoff_velocity: 0.77700935291487205
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 91.1648
  max_constraint_violation: 4.91363e-06
  feasible: true
  evaluations: 562
  seconds: 0.0944273
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.1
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
  constraint.periodicity: -4.24074e-06
  constraint.eigenvalue: -0.525967
  constraint.phase_velocity: -13.5223
  constraint.torque_q31: -0.997924
  constraint.torque_q32: -0.991418
  constraint.torque_q41: -0.998698
  constraint.torque_q42: -0.97743
  constraint.normal_force: 4.91363e-06
  constraint.friction+: -0.019198
  constraint.friction-: -0.167396
  constraint.torso: -0.899381
  constraint.clearance: 9.03647e-08
  constraint.corner_previous_front: -0.232865
  constraint.corner_current_front: -3.42743
  constraint.clearance_mid: -3.51815
  constraint.swing_descent: -4.17113
  constraint.impact_friction+: -0.733173
  constraint.impact_friction-: -0.235354
  constraint.liftoff: -0.354705
  constraint.speed_min: -1.69345
