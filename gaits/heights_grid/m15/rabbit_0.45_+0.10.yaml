format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3505183245684072
  theta_minus: 0.25974556728690834
bezier:
  degree: 5
  coefficients:
    q31: [-1.1405499415169809, -1.7112557657317216, -0.75919063788556251, 0.30754644522899649, 0.19887038246780547, -0.14320600745170337]
    q32: [-0.14320600745170337, -0.74090523480251713, 1.2534115651220334, -1.366806664318065, -1.5, -1.1405499415169809]
    q41: [0.93549348034370639, 1.1299417735192787, 0, 2.4087499437544166e-21, 7.8830312376303537e-22, 0.16133339592378251]
    q42: [0.16133339592378251, 0.39795565728980831, 1.8, 0.95108472741225758, 1.8, 0.93549348034370639]
properties:
  dtheta_plus: 0.49345458062847747
  step_length: 0.44999999999999996
  step_height: 0.10000000000000001
  step_duration: 1.4369798900528323
  speed: 0.31315678327513347
  max_abs_torque: 107.75223018279065
  min_normal_force_mg: 1.1241234813621972
  max_friction_ratio: 0.35413791563945818
  swing_clearance_mid: 0.21071756915697601
  cost_of_transport: 0.65662345684048673
  torque_cost: 7651.7576813367295
  zero_dynamics_eigenvalue: 0.5245509575903804
  impact_friction_ratio: 0.12058581262509965
  liftoff_velocity: 0.11380344688902222
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7651.76
  max_constraint_violation: 1.89346e-06
  feasible: true
  evaluations: 4780
  seconds: 0.765827
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.1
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
  constraint.periodicity: -1.89346e-06
  constraint.eigenvalue: -0.375449
  constraint.phase_velocity: -0.566516
  constraint.torque_q31: -0.80644
  constraint.torque_q32: -0.797144
  constraint.torque_q41: -0.483974
  constraint.torque_q42: -0.97126
  constraint.normal_force: -0.924123
  constraint.friction+: -0.366441
  constraint.friction-: -0.267635
  constraint.torso: 3.47897e-11
  constraint.reach: -7.17648e-12
  constraint.clearance: -1.03548e-11
  constraint.corner_current_back: -2.94735
  constraint.corner_target_near: -2.28067
  constraint.clearance_mid: -3.21435
  constraint.swing_descent: -19.6984
  constraint.impact_friction+: -0.376685
  constraint.impact_friction-: -0.616122
  constraint.liftoff: -0.174147
  constraint.speed_min: -0.0439003
