format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11348060005198567
  theta_minus: 0.35815196690430823
bezier:
  degree: 5
  coefficients:
    q31: [-0.088570003928684124, 0.094571300913662906, 0.0057395996802665945, 0.22423422926145384, 0.10556124741610477, 0.053607743661563248]
    q32: [0.053607743661563248, -0.093795505000164162, -0.65274473209518502, -0.6211448716779242, -0.32603465635348627, -0.088570003928684124]
    q41: [0.11752774957115145, -0.074124048045442065, 0, 0, 0.4562672350835203, 0.77643738830324449]
    q42: [0.77643738830324449, 1.2009772723513159, 1.8, 1.8, 0.85650632632145196, 0.11752774957115145]
properties:
  dtheta_plus: 0.74333995241117701
  step_length: 0.34999999999999998
  step_height: -0.10000000000000001
  step_duration: 0.60705623610648463
  speed: 0.57655284499639992
  max_abs_torque: 20.027298646786168
  min_normal_force_mg: 0.20000068147787639
  max_friction_ratio: 0.26357721878896412
  swing_clearance_mid: 0.21923164173318718
  cost_of_transport: 0.19691230113617231
  torque_cost: 109.44795988060318
  zero_dynamics_eigenvalue: 0.35406878028998356
  impact_friction_ratio: 0.18506075938588912
  liftoff_velocity: 0.72393336113688633
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 109.447
  max_constraint_violation: 9.01973e-06
  feasible: true
  evaluations: 850
  seconds: 0.311704
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.1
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
  constraint.periodicity: -9.01973e-06
  constraint.eigenvalue: -0.545931
  constraint.phase_velocity: -6.2027
  constraint.torque_q31: -0.999169
  constraint.torque_q32: -0.995194
  constraint.torque_q41: -0.982174
  constraint.torque_q42: -0.995455
  constraint.normal_force: 3.47386e-06
  constraint.friction+: -0.0609696
  constraint.friction-: -0.139027
  constraint.torso: -0.860543
  constraint.clearance: -4.1602e-07
  constraint.corner_previous_front: -0.249973
  constraint.corner_current_front: -3.02711
  constraint.clearance_mid: -3.38463
  constraint.swing_descent: -6.83951
  constraint.impact_friction+: -0.673623
  constraint.impact_friction-: -0.309681
  constraint.liftoff: -0.441267
