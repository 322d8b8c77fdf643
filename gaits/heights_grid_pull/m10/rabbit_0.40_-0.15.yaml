format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.21623801954436311
  theta_minus: 0.34917771367007772
bezier:
  degree: 5
  coefficients:
    q31: [-0.25104145662754374, -0.25438114234314929, -0.082186016580480789, 0.4348735091957957, -0.16214816930625905, -0.18390836646859651]
    q32: [-0.18390836646859651, -0.3677548479543703, -0.45955461471040265, -0.72272736332912557, -0.54309592319288891, -0.25104145662754374]
    q41: [0.16358887338088446, -0.087752013872343715, 1.4717197458543468e-20, 0.37048350265429564, 0.97298056100170127, 1.1601541594918716]
    q42: [1.1601541594918716, 1.2580660341919607, 1.1515199080630494, 1.7406057529581251, 0.67446289338217524, 0.16358887338088446]
properties:
  dtheta_plus: 0.51541881599294026
  step_length: 0.39999999999999991
  step_height: -0.14999999999999999
  step_duration: 1.333317552810213
  speed: 0.30000355065972545
  max_abs_torque: 76.576000428690008
  min_normal_force_mg: 0.96902180396093773
  max_friction_ratio: 0.48187485309971739
  swing_clearance_mid: 0.14016291211465326
  cost_of_transport: 0.54974635549496975
  torque_cost: 4155.5032983982819
  zero_dynamics_eigenvalue: 0.45206879369309699
  impact_friction_ratio: 0.13817465982421412
  liftoff_velocity: 0.32853297210510579
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4155.51
  max_constraint_violation: 6.97027e-06
  feasible: true
  evaluations: 3145
  seconds: 0.760309
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: 1.17318e-06
  constraint.eigenvalue: -0.447931
  constraint.phase_velocity: -0.191941
  constraint.torque_q31: -0.927707
  constraint.torque_q32: -0.982395
  constraint.torque_q41: -0.74148
  constraint.torque_q42: -0.998403
  constraint.normal_force: -0.770335
  constraint.friction+: -0.0192517
  constraint.friction-: -0.47756
  constraint.torso: -0.706128
  constraint.contact_pull: 2.94038e-06
  constraint.reach: -0.4
  constraint.clearance: 2.47008e-07
  constraint.corner_previous_front: 6.97027e-06
  constraint.corner_current_front: -2.5207
  constraint.clearance_mid: -1.80326
  constraint.swing_descent: -7.31919
  constraint.touchdown_forward: 3.03132e-07
  constraint.impact_friction+: -0.632168
  constraint.impact_friction-: -0.35842
  constraint.liftoff: -0.229155
  constraint.speed_min: -1.76055e-06
