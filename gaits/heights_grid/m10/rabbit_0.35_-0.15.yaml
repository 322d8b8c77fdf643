format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.094163653811072529
  theta_minus: 0.40300091001519961
bezier:
  degree: 5
  coefficients:
    q31: [-0.054314668482468964, 0.1593529042462411, -0.047371382218576973, 0.18107777858512858, 0.055656043911437157, 0.0032924631207242316]
    q32: [0.0032924631207242316, -0.11447579833747033, -0.82668664673612358, -0.52434017535630328, -0.30717522033579853, -0.054314668482468964]
    q41: [0.12627625608656806, -0.12948501675987106, 1.1648833842004566e-17, 0.25782857937116049, 0.69700616606005328, 1.0053911205327257]
    q42: [1.0053911205327257, 1.3704814207856144, 1.8, 1.8, 0.95618936936217414, 0.12627625608656806]
properties:
  dtheta_plus: 0.67529621802623174
  step_length: 0.34999999999999987
  step_height: -0.14999999999999999
  step_duration: 0.63611958653709766
  speed: 0.55021100970232162
  max_abs_torque: 15.379951654913125
  min_normal_force_mg: 0.19940473356345401
  max_friction_ratio: 0.22652556503580845
  swing_clearance_mid: 0.22563721634428971
  cost_of_transport: 0.30141938836080057
  torque_cost: 208.65884174663452
  zero_dynamics_eigenvalue: 0.27152239326461908
  impact_friction_ratio: 0.15265206942095105
  liftoff_velocity: 0.68032756328249033
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 208.659
  max_constraint_violation: 2.18862e-06
  feasible: true
  evaluations: 901
  seconds: 0.216833
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 3.2862e-07
  constraint.eigenvalue: -0.628478
  constraint.phase_velocity: -4.71228
  constraint.torque_q31: -0.997068
  constraint.torque_q32: -0.991084
  constraint.torque_q41: -0.993365
  constraint.torque_q42: -0.989511
  constraint.normal_force: 2.18862e-06
  constraint.friction+: -0.0875509
  constraint.friction-: -0.101537
  constraint.torso: -0.828355
  constraint.clearance: -1.26134e-09
  constraint.corner_previous_front: -0.135924
  constraint.corner_current_front: -3.3951
  constraint.clearance_mid: -3.51274
  constraint.swing_descent: -8.10274
  constraint.impact_friction+: -0.645178
  constraint.impact_friction-: -0.34337
  constraint.liftoff: -0.362363
  constraint.speed_min: -0.834036
