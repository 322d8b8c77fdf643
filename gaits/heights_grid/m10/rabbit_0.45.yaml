format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26125653454099462
  theta_minus: 0.31326103989764781
bezier:
  degree: 5
  coefficients:
    q31: [-0.52124506884564281, -0.37604436857609536, -0.37166939671270011, 0.43029636003032318, 0.092646061608325433, 0.22026149306161424]
    q32: [0.22026149306161424, 0.17035134954601608, -0.57941442691177436, 0.098614190735002827, -1.0254187255349168, -0.52124506884564281]
    q41: [0.35009761291423441, 0.11504440189673698, 1.2705494208814505e-20, 5.0969148809843455e-18, 0, 0.01611963797700507]
    q42: [0.01611963797700507, 0.12013261668222407, 1.567884238595689, 1.0621501085554939, 1.7756919952954482, 0.35009761291423441]
properties:
  dtheta_plus: 0.81994957781690814
  step_length: 0.44999999999999996
  step_duration: 1.127384680650195
  speed: 0.39915390702352993
  max_abs_torque: 48.030934244723142
  min_normal_force_mg: 0.62773500662372195
  max_friction_ratio: 0.3985619848602095
  swing_clearance_mid: 0.15779435073166592
  cost_of_transport: 0.2280581877150136
  torque_cost: 421.3131629697404
  zero_dynamics_eigenvalue: 0.60613679152023325
  impact_friction_ratio: 0.38851078402146921
  liftoff_velocity: 0.43914023799042856
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 421.312
  max_constraint_violation: 3.13919e-06
  feasible: true
  evaluations: 3620
  seconds: 0.561593
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -3.13919e-06
  constraint.eigenvalue: -0.293863
  constraint.phase_velocity: -1.92162
  constraint.torque_q31: -0.98158
  constraint.torque_q32: -0.917901
  constraint.torque_q41: -0.996493
  constraint.torque_q42: -0.897467
  constraint.normal_force: -0.427733
  constraint.friction+: -0.0636755
  constraint.friction-: -0.36339
  constraint.torso: -0.748373
  constraint.reach: -0.4
  constraint.clearance: -0.0612919
  constraint.clearance_mid: -2.15589
  constraint.swing_descent: -5.75691
  constraint.impact_friction+: -0.828202
  constraint.impact_friction-: -0.103922
  constraint.liftoff: -0.346724
  constraint.speed_min: -0.330542
