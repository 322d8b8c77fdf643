format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23402390492087832
  theta_minus: 0.27414755230265087
bezier:
  degree: 5
  coefficients:
    q31: [-0.48702637390233011, -0.32854339410313743, -0.18566400658213189, 0.10953264342488402, 0.03934239794736627, 0.13882886159965446]
    q32: [0.13882886159965446, 0.15590466618973176, 0.021167520696446025, -0.68952255508878757, -0.79540830301938203, -0.48702637390233011]
    q41: [0.29412955061974122, 0.15775993722665929, 1.5939940415033393e-17, 3.196694671829131e-20, 7.3330320715508617e-17, 0.058761994062830503]
    q42: [0.058761994062830503, 0.17257694812048519, 0.59668760515881103, 1.8, 1.1117104728761786, 0.29412955061974122]
properties:
  dtheta_plus: 0.9452734509854529
  step_length: 0.39999999999999997
  step_duration: 0.83306309759904262
  speed: 0.48015570627583115
  max_abs_torque: 18.1585374320657
  min_normal_force_mg: 0.70506283697893302
  max_friction_ratio: 0.38509784586272305
  swing_clearance_mid: 0.11103949587550571
  cost_of_transport: 0.11908282324691113
  torque_cost: 148.62671446429067
  zero_dynamics_eigenvalue: 0.65470616042967744
  impact_friction_ratio: 0.41702075520766091
  liftoff_velocity: 0.42954974622384995
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --out gaits/library (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: c1e80fb-dirty
  date: 2026-12-13T13:41:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 148.626
  max_constraint_violation: 2.74212e-06
  feasible: true
  evaluations: 650
  seconds: 0.169265
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.74212e-06
  constraint.eigenvalue: -0.245294
  constraint.phase_velocity: -3.47831
  constraint.torque_q31: -0.985345
  constraint.torque_q32: -0.989758
  constraint.torque_q41: -0.994608
  constraint.torque_q42: -0.997249
  constraint.normal_force: -0.505062
  constraint.friction+: -0.151519
  constraint.friction-: -0.347011
  constraint.clearance: -0.00198158
  constraint.clearance_mid: -1.22079
  constraint.swing_descent: -3.51215
  constraint.impact_friction+: -0.93867
  constraint.impact_friction-: -0.168883
  constraint.liftoff: -0.341147
