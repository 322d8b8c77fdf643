format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50001172600574917
  theta_minus: 0.34786114419177949
bezier:
  degree: 5
  coefficients:
    q31: [-1.2258309272087884, -1.2824931932463148, -0.68924203399600448, -0.20694979249431694, -0.97380931281179173, -0.37342484287547439]
    q32: [-0.37342484287547439, 0.18538619886121066, -0.25955076353468437, -1.4532071999892215, -1.4999985, -1.2258309272087884]
    q41: [0.28017332005352708, 0.77530070335938506, 1.2146452463626667e-18, 0, 0.90266525876925707, 0.27110689178195641]
    q42: [0.27110689178195641, -0.52384694687872924, 1.753272274776456, 1.5886642789458121, 0.27731174656721647, 0.28017332005352708]
properties:
  dtheta_plus: 1.5891455873476175
  step_length: 0.65000000000000002
  step_height: 0.050000000000000003
  step_duration: 1.0424388576467802
  speed: 0.62353776936838423
  max_abs_torque: 103.36748395155261
  min_normal_force_mg: 0.91844864656164182
  max_friction_ratio: 0.49998571295411071
  swing_clearance_mid: 0.10457168894221014
  cost_of_transport: 0.33090066796064221
  torque_cost: 2126.9008197944522
  zero_dynamics_eigenvalue: 0.76665025475747595
  impact_friction_ratio: 0.39454259546500908
  liftoff_velocity: 0.3520649424217267
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2126.88
  max_constraint_violation: 8.94533e-06
  feasible: true
  evaluations: 3349
  seconds: 0.844203
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.05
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
  constraint.periodicity: -8.94533e-06
  constraint.eigenvalue: -0.13335
  constraint.phase_velocity: -4.10733
  constraint.torque_q31: -0.525098
  constraint.torque_q32: -0.94087
  constraint.torque_q41: -0.920188
  constraint.torque_q42: -0.928955
  constraint.normal_force: -0.718446
  constraint.friction+: -0.128428
  constraint.friction-: -7.89841e-06
  constraint.torso: 3.05212e-10
  constraint.clearance: -2.6689e-07
  constraint.corner_current_back: -1.49483
  constraint.corner_target_near: 4.2723e-06
  constraint.clearance_mid: -1.09143
  constraint.swing_descent: -3.39736
  constraint.impact_friction+: -0.832119
  constraint.impact_friction-: -0.0980983
  constraint.liftoff: -0.169736
  constraint.speed_min: -1.07868
