format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43185246574100744
  theta_minus: 0.029556853183660879
bezier:
  degree: 5
  coefficients:
    q31: [-1.6318524657207623, -2.7979739432200477, 0.12727090870687341, -0.88699956146166004, -0.1384531129481045, -0.57080424374995808]
    q32: [-0.57080424374995808, -1.0082922068562286, 1.4999999999983356, 1.4999999999994749, -1.4999999999908058, -1.6318524657207623]
    q41: [1.2, 1.1670926903011243, 0, 0, 1.8, 0.0007221939077278048]
    q42: [0.0007221939077278048, -1.5439372357844876, 1.7999999999971681, 1.8, 1.8, 1.2]
properties:
  dtheta_plus: 0
  step_length: 0.3000000000000001
  step_height: 0.20000000000000001
  step_duration: 461409.31892466941
  speed: 6.5018192675249953e-07
  max_abs_torque: 446.41355443699604
  min_normal_force_mg: 0.29760654230136913
  max_friction_ratio: 1.352058695177079
  swing_clearance_mid: 0.64165544868850621
  cost_of_transport: 4.5637474277239614
  torque_cost: 58478694733.542168
  zero_dynamics_eigenvalue: 0.56721540981245644
  impact_friction_ratio: 0.45118451234216927
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.3 m, height 0.2 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5.81234e+10
  max_constraint_violation: 1991.49
  feasible: false
  evaluations: 1020
  seconds: 0.197741
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
  settings.step_height: 0.2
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
  constraint.periodicity: -1.65179
  constraint.eigenvalue: -0.332785
  constraint.phase_velocity: 1991.49
  constraint.torque_q31: 6.9357
  constraint.torque_q32: 3.36441
  constraint.torque_q41: 2.74322
  constraint.torque_q42: -0.923371
  constraint.normal_force: -0.104332
  constraint.friction+: -0.0281079
  constraint.friction-: 1.02771
  constraint.clearance: 0.165785
  constraint.corner_current_back: -3.24632
  constraint.corner_target_near: -0.328469
  constraint.clearance_mid: -11.8331
  constraint.swing_descent: -42.265
  constraint.impact_friction+: -0.135648
  constraint.impact_friction-: -0.958173
  constraint.liftoff: -0.419904
