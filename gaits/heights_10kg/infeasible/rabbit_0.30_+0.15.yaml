format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35410635711715932
  theta_minus: 0.092095678754204158
bezier:
  degree: 5
  coefficients:
    q31: [-1.2927440760654911, -2.2727264038334063, -1.1105738330138106, 0.18946581830257098, 0.18625349867468291, -0.50912979626977095]
    q32: [-0.50912979626977095, -1.6624586680125419, 1.4999999999996474, -1.4999837659428192, -1.4999999999996312, -1.2927440760654911]
    q41: [1.2000012, 1.5885478449865846, 7.8563894807207941e-07, 2.2372729717611059e-05, 3.2164593395022632e-12, 0.52517671215128647]
    q42: [0.52517671215128647, 1.3110412426858753, 1.7999999733885588, 0.60759802935693163, 1.7999999810433078, 1.2000012]
properties:
  dtheta_plus: 0.27211481952824368
  step_length: 0.29999999999999999
  step_height: 0.14999999999999999
  step_duration: 79573.445301441185
  speed: 3.7701019336731746e-06
  max_abs_torque: 619041602.89717662
  min_normal_force_mg: -1207781.3773841523
  max_friction_ratio: 125.36912208078954
  swing_clearance_mid: 0.21872370282299186
  cost_of_transport: 125471.93345979814
  torque_cost: 37174837516055.406
  zero_dynamics_eigenvalue: 84933.188861250237
  impact_friction_ratio: 0.32043959787014803
  liftoff_velocity: 0.083889339822815268
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.3 m, height 0.15 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.88839e+16
  max_constraint_violation: 2.52857e+10
  feasible: false
  evaluations: 869
  seconds: 0.195826
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.15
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
  constraint.periodicity: -65983.8
  constraint.eigenvalue: 84932.3
  constraint.phase_velocity: 7.83798e+09
  constraint.torque_q31: 2.52857e+10
  constraint.torque_q32: 9.02732e+09
  constraint.torque_q41: 3.904e+09
  constraint.torque_q42: 5.45348e+08
  constraint.normal_force: 177403
  constraint.friction+: 57200.8
  constraint.friction-: 146505
  constraint.clearance: 0.0761823
  constraint.corner_current_back: -2.80153
  constraint.corner_target_near: -1.42215
  constraint.clearance_mid: -3.37447
  constraint.swing_descent: -31.0519
  constraint.impact_friction+: -0.170996
  constraint.impact_friction-: -0.781307
  constraint.liftoff: -0.195345
