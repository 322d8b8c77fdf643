format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25699266284159278
  theta_minus: 0.44955806203048343
bezier:
  degree: 5
  coefficients:
    q31: [-0.37013015440045782, -0.17101244026993714, -0.010430678736821887, 0.12674222044982258, 0.2317865625254058, 0.4069516511791807]
    q32: [0.4069516511791807, 0.41429245476839927, 0.0017147229661843384, -0.77090167621983896, -0.74531844117742929, -0.37013015440045782]
    q41: [0.18793541123602775, 0.044478034207492606, 0, 1.0779501737274062e-16, 1.0093065705633615e-18, 0.046873249820903073]
    q42: [0.046873249820903073, 0.22314917152898184, 1.548195704795843, 1.7999999999999998, 1.2041982907003992, 0.18793541123602775]
properties:
  dtheta_plus: 1.1739192971149315
  step_length: 0.55000000000000004
  step_height: -0.050000000000000003
  step_duration: 0.78419605339798337
  speed: 0.70135522566940578
  max_abs_torque: 17.849791545305045
  min_normal_force_mg: 0.60097495570884596
  max_friction_ratio: 0.50001154238115986
  swing_clearance_mid: 0.20193461260712681
  cost_of_transport: 0.13098513856244579
  torque_cost: 105.85512992292465
  zero_dynamics_eigenvalue: 0.49811807957401688
  impact_friction_ratio: 0.41172742288153541
  liftoff_velocity: 0.60914374589503384
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 105.855
  max_constraint_violation: 6.93547e-06
  feasible: true
  evaluations: 682
  seconds: 0.167935
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: 5.35699e-08
  constraint.eigenvalue: -0.401882
  constraint.phase_velocity: -8.80128
  constraint.torque_q31: -0.994141
  constraint.torque_q32: -0.996289
  constraint.torque_q41: -0.999093
  constraint.torque_q42: -0.985839
  constraint.normal_force: -0.400975
  constraint.friction+: 6.93547e-06
  constraint.friction-: -0.283968
  constraint.torso: -0.918154
  constraint.clearance: 1.07887e-06
  constraint.corner_previous_front: -0.737782
  constraint.corner_current_front: -2.85477
  constraint.clearance_mid: -3.03869
  constraint.swing_descent: -2.38882
  constraint.impact_friction+: -0.843065
  constraint.impact_friction-: -0.0816248
  constraint.liftoff: -0.317146
  constraint.speed_min: -1.33785
