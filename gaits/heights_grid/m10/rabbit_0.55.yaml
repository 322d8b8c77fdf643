format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33436537647664749
  theta_minus: 0.37250623433201008
bezier:
  degree: 5
  coefficients:
    q31: [-0.76429646283962205, -0.80921261226417296, -0.3571661371258924, 0.32995848637702291, -0.052544549360152702, 0.10020831664323077]
    q32: [0.10020831664323077, -0.04805318401743644, -0.18913364752196793, 0.099599997446098917, -1.2224208396793041, -0.76429646283962205]
    q41: [0.33534660207730116, 0.34208001953059614, 2.3293406049493259e-21, 0, 1.0587911840678754e-21, 0.020080264728910762]
    q42: [0.020080264728910762, 0.1807235082936407, 1.4432525843356769, 0.77060574997384057, 1.632826676546749, 0.33534660207730116]
properties:
  dtheta_plus: 0.86297357372113448
  step_length: 0.55000000000000004
  step_duration: 1.1823117172956998
  speed: 0.46519034866542164
  max_abs_torque: 56.74491871260372
  min_normal_force_mg: 0.47745028415926377
  max_friction_ratio: 0.49999993941171045
  swing_clearance_mid: 0.14946068571767057
  cost_of_transport: 0.20160634872665328
  torque_cost: 703.58178750211118
  zero_dynamics_eigenvalue: 0.51882017098431976
  impact_friction_ratio: 0.45154877227732043
  liftoff_velocity: 0.42881035461734207
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 703.58
  max_constraint_violation: 1.2493e-06
  feasible: true
  evaluations: 7238
  seconds: 1.12582
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -1.2493e-06
  constraint.eigenvalue: -0.38118
  constraint.phase_velocity: -2.4073
  constraint.torque_q31: -0.946269
  constraint.torque_q32: -0.856889
  constraint.torque_q41: -0.9953
  constraint.torque_q42: -0.937665
  constraint.normal_force: -0.277449
  constraint.friction+: 1.11241e-07
  constraint.friction-: -0.367326
  constraint.torso: -0.45463
  constraint.reach: -0.4
  constraint.clearance: -0.125344
  constraint.clearance_mid: -1.98921
  constraint.swing_descent: -3.82173
  constraint.impact_friction+: -0.867234
  constraint.impact_friction-: -0.0441581
  constraint.liftoff: -0.277375
  constraint.speed_min: -0.550646
