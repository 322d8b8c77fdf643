format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18900379124673322
  theta_minus: 0.52993335864944524
bezier:
  degree: 5
  coefficients:
    q31: [-0.19585171409570623, 0.025544704784108196, 0.18247181368496446, 0.23996590994413103, 0.39445504224519057, 0.46083566230767281]
    q32: [0.46083566230767281, 0.35687249247059294, -0.06695781937149041, -0.70164422463497256, -0.50468654153786907, -0.19585171409570623]
    q41: [0.16343616127840979, 0.0014068943031449177, 0, 1.0030299463589408e-17, 0.069232255148531763, 0.28793570826400855]
    q42: [0.28793570826400855, 0.69819147777637425, 1.7999999999999983, 1.8, 1.1237617963945448, 0.16343616127840979]
properties:
  dtheta_plus: 1.2416802112498806
  step_length: 0.55000000000000004
  step_height: -0.10000000000000001
  step_duration: 0.61501836623419215
  speed: 0.89428223642766169
  max_abs_torque: 18.818170933819854
  min_normal_force_mg: 0.20000011830238326
  max_friction_ratio: 0.60004641654742152
  swing_clearance_mid: 0.23256758005974107
  cost_of_transport: 0.12751200816662062
  torque_cost: 72.110458130137147
  zero_dynamics_eigenvalue: 0.38875362265713326
  impact_friction_ratio: 0.34695141363161941
  liftoff_velocity: 0.76769290536881485
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 72.1105
  max_constraint_violation: 9.28287e-06
  feasible: true
  evaluations: 561
  seconds: 0.08932
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: 7.75021e-07
  constraint.eigenvalue: -0.511246
  constraint.phase_velocity: -17.8908
  constraint.torque_q31: -0.997173
  constraint.torque_q32: -0.997288
  constraint.torque_q41: -0.999305
  constraint.torque_q42: -0.984261
  constraint.normal_force: -3.50395e-07
  constraint.friction+: 9.28287e-06
  constraint.friction-: -0.24001
  constraint.clearance: 7.91303e-07
  constraint.corner_previous_front: -0.314753
  constraint.corner_current_front: -3.3187
  constraint.clearance_mid: -3.65135
  constraint.swing_descent: -3.77921
  constraint.impact_friction+: -0.894635
  constraint.impact_friction-: -0.239068
  constraint.liftoff: -0.342519
