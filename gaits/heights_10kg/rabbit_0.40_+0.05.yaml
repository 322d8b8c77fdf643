format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30441291639291235
  theta_minus: 0.21576354066113973
bezier:
  degree: 5
  coefficients:
    q31: [-0.91088357952106247, -0.92767033488585038, -0.44038478890793809, 0.3150978044778035, -0.18139590885750875, -0.16403346358499177]
    q32: [-0.16403346358499177, -0.35859641135048625, -0.39098908881088645, -1.0409368890760577, -1.4999984999999987, -0.91088357952106247]
    q41: [0.59738341940307782, 0.53435004609036896, 2.53517299926391e-17, 0, 3.9264891251583612e-16, 0.1440361016390406]
    q42: [0.1440361016390406, 0.3964180091824866, 1.8, 1.8, 1.8, 0.59738341940307782]
properties:
  dtheta_plus: 0.68043397619525625
  step_length: 0.40000000000000002
  step_height: 0.050000000000000003
  step_duration: 1.1760654689371945
  speed: 0.34011711980752085
  max_abs_torque: 48.633970648958815
  min_normal_force_mg: 0.75909913224967696
  max_friction_ratio: 0.40686270275808101
  swing_clearance_mid: 0.21478676971631921
  cost_of_transport: 0.35471026698597308
  torque_cost: 1740.6517991732114
  zero_dynamics_eigenvalue: 0.55681526470225295
  impact_friction_ratio: 0.16681225667694405
  liftoff_velocity: 0.34245550902595179
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1740.64
  max_constraint_violation: 8.64463e-06
  feasible: true
  evaluations: 1481
  seconds: 0.548659
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.05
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
  constraint.periodicity: -8.64463e-06
  constraint.eigenvalue: -0.343185
  constraint.phase_velocity: -0.906405
  constraint.torque_q31: -0.896092
  constraint.torque_q32: -0.937811
  constraint.torque_q41: -0.912145
  constraint.torque_q42: -0.96852
  constraint.normal_force: -0.559095
  constraint.friction+: -0.0706978
  constraint.friction-: -0.404178
  constraint.torso: -0.40349
  constraint.clearance: -2.67873e-07
  constraint.corner_current_back: -4.21522
  constraint.corner_target_near: -0.301073
  constraint.clearance_mid: -3.29574
  constraint.swing_descent: -14.1329
  constraint.impact_friction+: -0.657724
  constraint.impact_friction-: -0.328647
  constraint.liftoff: -0.334558
