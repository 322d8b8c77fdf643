format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4282407628124717
  theta_minus: 0.35211773109813393
bezier:
  degree: 5
  coefficients:
    q31: [-1.447798816602438, -1.8847972151758674, -0.68372875656435039, 0.30142831222271704, -0.39429102863899129, -0.094297943242913684]
    q32: [-0.094297943242913684, 0.17875198150514598, 1.4999999999896214, -1.4999999999999751, -1.499999999997766, -1.447798816602438]
    q41: [1.1999999999987299, 1.488730452387097, 0, 0, 1.1126291344646122, 0.05371524110089243]
    q42: [0.05371524110089243, -1.0896739533081456, 1.7999999999994916, 1.8, 1.8, 1.1999999999987299]
properties:
  dtheta_plus: 0.819343341780574
  step_length: 0.55000000000000004
  step_height: 0.14999999999999999
  step_duration: 446105.62819394737
  speed: 1.2328918651545995e-06
  max_abs_torque: 153.41023687668138
  min_normal_force_mg: 0.25870704132250832
  max_friction_ratio: 0.53852681433034233
  swing_clearance_mid: 0.2662947536929603
  cost_of_transport: 0.81224207183347907
  torque_cost: 1613151224.1796865
  zero_dynamics_eigenvalue: 0.45674756826624158
  impact_friction_ratio: 0.080918138214943688
  liftoff_velocity: 0.069979405640443942
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.63692e+09
  max_constraint_violation: 42.6472
  feasible: false
  evaluations: 1279
  seconds: 0.327336
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.15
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
  constraint.periodicity: 0.0179274
  constraint.eigenvalue: -0.443252
  constraint.phase_velocity: 42.6472
  constraint.torque_q31: -0.932855
  constraint.torque_q32: -0.605516
  constraint.torque_q41: 0.000986477
  constraint.torque_q42: -0.908204
  constraint.normal_force: -0.0676042
  constraint.friction+: -0.237346
  constraint.friction-: 6.01507e-06
  constraint.torso: 3.01612e-08
  constraint.clearance: 0.00303186
  constraint.corner_current_back: -3.92818
  constraint.corner_target_near: -0.389517
  constraint.clearance_mid: -4.3259
  constraint.swing_descent: -11.3925
  constraint.impact_friction+: -0.579026
  constraint.impact_friction-: -0.417717
  constraint.liftoff: -0.0779654
  constraint.speed_min: 0.999996
