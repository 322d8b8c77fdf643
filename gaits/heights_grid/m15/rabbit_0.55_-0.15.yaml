format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15296307055591535
  theta_minus: 0.59034520028872639
bezier:
  degree: 5
  coefficients:
    q31: [-0.12298288921611769, 0.096999387871973236, 0.051682394956536599, 0.30140874470762941, 0.33366553996316245, 0.40314206090406757]
    q32: [0.40314206090406757, 0.28537148569070114, -0.40821173859952187, -0.6273026746969167, -0.46912050921836013, -0.12298288921611769]
    q41: [0.11992185279467991, -0.058164536305146883, 3.0211025709510377e-16, 1.6022678962179777e-18, 0.32045942387163578, 0.55428849424359283]
    q42: [0.55428849424359283, 0.95907093862352322, 1.8, 1.8, 1.1980207090040096, 0.11992185279467991]
properties:
  dtheta_plus: 1.1206869436743869
  step_length: 0.54999999999999993
  step_height: -0.14999999999999999
  step_duration: 0.60851898159568829
  speed: 0.90383376136889437
  max_abs_torque: 31.917470559770152
  min_normal_force_mg: 0.19873274690695747
  max_friction_ratio: 0.35622145671736521
  swing_clearance_mid: 0.23703958439397277
  cost_of_transport: 0.20136278185894288
  torque_cost: 132.81875155118519
  zero_dynamics_eigenvalue: 0.3193015818287635
  impact_friction_ratio: 0.24167363341433779
  liftoff_velocity: 0.77606249669829808
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 132.818
  max_constraint_violation: 9.79372e-06
  feasible: true
  evaluations: 546
  seconds: 0.0884277
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -9.79372e-06
  constraint.eigenvalue: -0.580698
  constraint.phase_velocity: -17.2132
  constraint.torque_q31: -0.99723
  constraint.torque_q32: -0.993574
  constraint.torque_q41: -0.992183
  constraint.torque_q42: -0.954723
  constraint.normal_force: 7.45531e-06
  constraint.friction+: -0.0461709
  constraint.friction-: -0.139712
  constraint.torso: -0.850098
  constraint.reach: -0.4
  constraint.clearance: -4.62555e-07
  constraint.corner_previous_front: -0.0921647
  constraint.corner_current_front: -3.68168
  constraint.clearance_mid: -3.74079
  constraint.swing_descent: -4.54363
  constraint.impact_friction+: -0.720919
  constraint.impact_friction-: -0.251098
  constraint.liftoff: -0.307692
  constraint.speed_min: -2.0128
