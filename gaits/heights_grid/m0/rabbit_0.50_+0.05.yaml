format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35087375706577129
  theta_minus: 0.30364620072118503
bezier:
  degree: 5
  coefficients:
    q31: [-1.0942510262958605, -1.282250733717891, -0.74805448796904916, 0.58864173834535005, -0.13740014444063817, -0.15405860156533718]
    q32: [-0.15405860156533718, -0.39746888905902644, -0.75627366034721755, -0.51426085161257806, -1.4999999999981022, -1.0942510262958605]
    q41: [0.64160437985201058, 0.7346925908802574, 1.4934884925987825e-20, 8.025434738798555e-13, 2.1118845731641821e-15, 0.070259445964876738]
    q42: [0.070259445964876738, 0.23562093036573042, 1.799999999999071, 1.7999999999997331, 1.7999999999991672, 0.64160437985201058]
properties:
  dtheta_plus: 0.80031464723073364
  step_length: 0.49999999999999978
  step_height: 0.050000000000000003
  step_duration: 1.1887428940195697
  speed: 0.42061239862332128
  max_abs_torque: 41.365797316183532
  min_normal_force_mg: 0.52817082525519965
  max_friction_ratio: 0.49999994099040307
  swing_clearance_mid: 0.21733747905084269
  cost_of_transport: 0.24573075563495292
  torque_cost: 1090.8047669854386
  zero_dynamics_eigenvalue: 0.4658789220358982
  impact_friction_ratio: 0.28945985774657723
  liftoff_velocity: 0.31813166516962621
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1090.8
  max_constraint_violation: 2.77811e-06
  feasible: true
  evaluations: 461
  seconds: 0.114417
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -2.77811e-06
  constraint.eigenvalue: -0.434121
  constraint.phase_velocity: -2.35535
  constraint.torque_q31: -0.924338
  constraint.torque_q32: -0.958644
  constraint.torque_q41: -0.947123
  constraint.torque_q42: -0.985338
  constraint.normal_force: -0.32817
  constraint.friction+: 3.49182e-07
  constraint.friction-: -0.301584
  constraint.torso: -0.102332
  constraint.clearance: -4.78339e-10
  constraint.corner_current_back: -4.2569
  constraint.corner_target_near: -2.99876e-10
  constraint.clearance_mid: -3.34675
  constraint.swing_descent: -10.7277
  constraint.impact_friction+: -0.75833
  constraint.impact_friction-: -0.202238
  constraint.liftoff: -0.268886
  constraint.speed_min: -0.402071
