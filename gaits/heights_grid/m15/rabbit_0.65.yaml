format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42257448663127978
  theta_minus: 0.42107700328200015
bezier:
  degree: 5
  coefficients:
    q31: [-0.9151946907548274, -0.88691102998220928, -0.27160028630375921, -0.10299234850041331, -0.60286547107720123, -0.076907451475786259]
    q32: [-0.076907451475786259, 0.34111214101492482, 0.4231697628987906, -0.71043907501156323, -1.3978230162464578, -0.9151946907548274]
    q41: [0.24389052867398042, 0.53159592389071786, 0, 9.3173624197973037e-21, 0.63197705534034232, 0.25461902994245789]
    q42: [0.25461902994245789, -0.31336818799715138, 0.92129661040290456, 1.054439289402056, 1.0269271481520366, 0.24389052867398042]
properties:
  dtheta_plus: 1.3841910670660347
  step_length: 0.65000000000000002
  step_duration: 1.0152564575531615
  speed: 0.64023232274389574
  max_abs_torque: 90.471661462830482
  min_normal_force_mg: 0.78028027751886186
  max_friction_ratio: 0.48446667794281351
  swing_clearance_mid: 0.10072404588708733
  cost_of_transport: 0.27391673958469731
  torque_cost: 1437.787367677809
  zero_dynamics_eigenvalue: 0.5862155252620197
  impact_friction_ratio: 0.49999803207900301
  liftoff_velocity: 0.47761030698105572
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1437.78
  max_constraint_violation: 5.91411e-06
  feasible: true
  evaluations: 3978
  seconds: 0.678099
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -5.91411e-06
  constraint.eigenvalue: -0.313784
  constraint.phase_velocity: -4.85835
  constraint.torque_q31: -0.636212
  constraint.torque_q32: -0.706714
  constraint.torque_q41: -0.96273
  constraint.torque_q42: -0.976164
  constraint.normal_force: -0.580276
  constraint.friction+: -0.0121203
  constraint.friction-: -0.239154
  constraint.torso: -0.315348
  constraint.reach: -0.4
  constraint.clearance: -2.15822e-06
  constraint.clearance_mid: -1.01448
  constraint.swing_descent: -1.77175
  constraint.impact_friction+: -0.894426
  constraint.impact_friction-: -1.76016e-06
  constraint.liftoff: -0.200865
  constraint.speed_min: -1.13416
