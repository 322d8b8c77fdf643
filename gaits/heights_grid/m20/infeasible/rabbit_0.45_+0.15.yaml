format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37850990749746316
  theta_minus: 0.26353275918781088
bezier:
  degree: 5
  coefficients:
    q31: [-1.2111757256118665, -1.9838646951973742, -0.93489165247050954, -0.47002430246095617, 0.4617939107397272, -0.12064619656827974]
    q32: [-0.12064619656827974, -0.91892064385107064, 1.4999999999705043, -0.81267663667119339, -1.462802632142524, -1.2111757256118665]
    q41: [1.2000012, 1.5086439944309205, 2.9150316850984658e-12, 1.5655718122180973, 1.7638015487113115e-12, 0.30302747528337437]
    q42: [0.30302747528337437, 0.68264851967862938, 1.7999999999988028, 1.7999999999171024, 1.7999999999960208, 1.2000012]
properties:
  dtheta_plus: 0.36348132270544498
  step_length: 0.44999999999999979
  step_height: 0.14999999999999999
  step_duration: 465481.68679589703
  speed: 9.6674050293478975e-07
  max_abs_torque: 128.71375584177173
  min_normal_force_mg: 1.1078123317906834
  max_friction_ratio: 0.31771293063988665
  swing_clearance_mid: 0.36711454547430533
  cost_of_transport: 1.0036974162340879
  torque_cost: 4909409887.0300274
  zero_dynamics_eigenvalue: 0.472684017561879
  impact_friction_ratio: 0.31277474212019718
  liftoff_velocity: 0.048622495931693252
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 21858
  max_constraint_violation: 0.204685
  feasible: false
  evaluations: 2006
  seconds: 0.355046
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.15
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
  constraint.periodicity: -0.204685
  constraint.eigenvalue: -0.427316
  constraint.phase_velocity: -3.12781
  constraint.torque_q31: -0.62883
  constraint.torque_q32: -0.806667
  constraint.torque_q41: 0.0268318
  constraint.torque_q42: -0.972968
  constraint.normal_force: -0.808368
  constraint.friction+: -0.412349
  constraint.friction-: -0.271554
  constraint.torso: 0.0472594
  constraint.reach: 0.00593524
  constraint.clearance: 0.0435373
  constraint.corner_current_back: -4.17745
  constraint.corner_target_near: -1.76199
  constraint.clearance_mid: -6.34229
  constraint.swing_descent: -21.9509
  constraint.impact_friction+: -0.178689
  constraint.impact_friction-: -0.775717
  constraint.liftoff: -0.106263
  constraint.speed_min: -0.112064
