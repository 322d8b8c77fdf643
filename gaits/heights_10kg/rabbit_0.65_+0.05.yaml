format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46684562906691857
  theta_minus: 0.38689845149928559
bezier:
  degree: 5
  coefficients:
    q31: [-1.32452370641988, -2.0238823790268778, -0.95555458464823517, 0.83124265826699362, -0.22510112958208162, -0.22575495871142548]
    q32: [-0.22575495871142548, -0.61758957477390053, -0.5958875334642455, 0.14218598773022764, -1.5, -1.32452370641988]
    q41: [0.515356154705923, 1.2499503986031724, 5.0520055911676165e-21, 0, 0, 0.025306820421422221]
    q42: [0.025306820421422221, 0.17611969594182425, 1.8, 0.99315585459354283, 1.0591346104837855, 0.515356154705923]
properties:
  dtheta_plus: 0.80525955930396409
  step_length: 0.65000000000000002
  step_height: 0.050000000000000003
  step_duration: 1.4389251912629695
  speed: 0.45172605493791085
  max_abs_torque: 76.911042099694214
  min_normal_force_mg: 0.6850088213483706
  max_friction_ratio: 0.49999997401496937
  swing_clearance_mid: 0.14255857230963798
  cost_of_transport: 0.3843533098189611
  torque_cost: 3124.0901183008823
  zero_dynamics_eigenvalue: 0.40820043708258541
  impact_friction_ratio: 0.33790980233314888
  liftoff_velocity: 0.23365463771273753
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3124.08
  max_constraint_violation: 1.58845e-06
  feasible: true
  evaluations: 3757
  seconds: 0.860376
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.05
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
  constraint.periodicity: -1.58845e-06
  constraint.eigenvalue: -0.4918
  constraint.phase_velocity: -1.71794
  constraint.torque_q31: -0.737602
  constraint.torque_q32: -0.838918
  constraint.torque_q41: -0.950405
  constraint.torque_q42: -0.996185
  constraint.normal_force: -0.485008
  constraint.friction+: 7.94932e-08
  constraint.friction-: -0.254827
  constraint.clearance: 4.47975e-13
  constraint.corner_current_back: -1.92141
  constraint.corner_target_near: 5.85337e-12
  constraint.clearance_mid: -1.85117
  constraint.swing_descent: -6.19523
  constraint.impact_friction+: -0.793814
  constraint.impact_friction-: -0.15356
  constraint.liftoff: -0.163006
