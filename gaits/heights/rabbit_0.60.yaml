format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36229493636208021
  theta_minus: 0.41496788162496884
bezier:
  degree: 5
  coefficients:
    q31: [-1.0916867012553899, -1.2419502625067238, -0.65638206739681781, 0.19370511292950729, -0.2354335926026109, -0.11419142183512637]
    q32: [-0.11419142183512637, -0.30191592393179761, -0.41818952325990227, -0.44643250065061163, -1.4748872241904267, -1.0916867012553899]
    q41: [0.41416435816088343, 0.55279195800060921, 0, 4.9395573352081779e-17, 1.8048578040094632e-16, 0.013699435294454386]
    q42: [0.013699435294454386, 0.17181717567006438, 1.3161994094338256, 1.7318680462073466, 1.6466825897670949, 0.41416435816088343]
properties:
  dtheta_plus: 0.9680379043831856
  step_length: 0.59999999999999998
  step_duration: 1.0522195485377706
  speed: 0.57022320183444331
  max_abs_torque: 52.047014619500899
  min_normal_force_mg: 0.38938181265439786
  max_friction_ratio: 0.59999985769814579
  swing_clearance_mid: 0.20877864758984016
  cost_of_transport: 0.20068485875432845
  torque_cost: 630.26489710285193
  zero_dynamics_eigenvalue: 0.42217987803621665
  impact_friction_ratio: 0.48884633493070234
  liftoff_velocity: 0.46123866600751479
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 630.262
  max_constraint_violation: 3.78193e-06
  feasible: true
  evaluations: 2244
  seconds: 0.354162
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -3.78193e-06
  constraint.eigenvalue: -0.47782
  constraint.phase_velocity: -5.04658
  constraint.torque_q31: -0.945201
  constraint.torque_q32: -0.879604
  constraint.torque_q41: -0.993041
  constraint.torque_q42: -0.984418
  constraint.normal_force: -0.189381
  constraint.friction+: 1.83382e-07
  constraint.friction-: -0.393194
  constraint.clearance: -0.144062
  constraint.clearance_mid: -3.17557
  constraint.swing_descent: -4.65311
  constraint.impact_friction+: -0.978219
  constraint.impact_friction-: -0.0998604
  constraint.liftoff: -0.270262
