format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.44363457004269669
  theta_minus: 0.34307340619744198
bezier:
  degree: 5
  coefficients:
    q31: [-1.6393827040671061, -3.3805994375239066, -0.05225396388421305, -0.52771745549629845, 0.86256323987396055, -0.38936596356431274]
    q32: [-0.38936596356431274, -2.1497490028920323, 1.4980820894024747, -1.4250859969878957, -1.4999993596984229, -1.6393827040671061]
    q41: [1.2, 1.5194793936104545, 1.2639319759810263e-21, 3.9042924912502906e-22, 9.0121658609897386e-19, 0.27338247147469036]
    q42: [0.27338247147469036, 0.62918582436389703, 1.8, 0.84067024981093641, 1.8, 1.2]
properties:
  dtheta_plus: 0.44439806725505826
  step_length: 0.54999999999999993
  step_height: 0.14999999999999999
  step_duration: 1.4637122744150972
  speed: 0.37575690906860859
  max_abs_torque: 82.678566586286223
  min_normal_force_mg: 0.54199033030035537
  max_friction_ratio: 0.32482583832617246
  swing_clearance_mid: 0.20999343091919176
  cost_of_transport: 1.1757432394359149
  torque_cost: 8585.9559269178062
  zero_dynamics_eigenvalue: 0.35119929751402679
  impact_friction_ratio: 0.33592978895135794
  liftoff_velocity: 0.11117412168348401
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8585.93
  max_constraint_violation: 5.27634e-06
  feasible: true
  evaluations: 1138
  seconds: 0.19015
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.15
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
  constraint.periodicity: -5.27634e-06
  constraint.eigenvalue: -0.548801
  constraint.phase_velocity: -0.0698625
  constraint.torque_q31: -0.697757
  constraint.torque_q32: -0.949569
  constraint.torque_q41: -0.750367
  constraint.torque_q42: -0.990806
  constraint.normal_force: -0.343704
  constraint.friction+: -0.257043
  constraint.friction-: -0.201155
  constraint.clearance: -1.33227e-13
  constraint.corner_current_back: -2.92518
  constraint.corner_target_near: -2.55064
  constraint.clearance_mid: -3.19987
  constraint.swing_descent: -25.3444
  constraint.impact_friction+: -0.250323
  constraint.impact_friction-: -0.887207
  constraint.liftoff: -0.19066
