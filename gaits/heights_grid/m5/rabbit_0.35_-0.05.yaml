format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14223656308576788
  theta_minus: 0.30998288690038794
bezier:
  degree: 5
  coefficients:
    q31: [-0.16031680624117664, 0.053361898409196334, 0.10085369377960028, 0.085282669795251315, 0.15329611966052556, 0.12547031511276516]
    q32: [0.12547031511276516, 0.010861666487656199, -0.37405255729481357, -0.82267009441412764, -0.43122712718032113, -0.16031680624117664]
    q41: [0.15129001724877641, -0.060402603095946, 0, 3.8704376431397203e-18, 0.18259950237876374, 0.48415467451320449]
    q42: [0.48415467451320449, 0.89313375737284662, 1.8, 1.8, 0.88889453498293391, 0.15129001724877641]
properties:
  dtheta_plus: 0.88479020185223378
  step_length: 0.34999999999999987
  step_height: -0.050000000000000003
  step_duration: 0.58677632554788084
  speed: 0.59647941602483745
  max_abs_torque: 12.761570309097186
  min_normal_force_mg: 0.19999439380822162
  max_friction_ratio: 0.47236610885013991
  swing_clearance_mid: 0.20943703044835926
  cost_of_transport: 0.12782438095009477
  torque_cost: 55.434440438642582
  zero_dynamics_eigenvalue: 0.47176529735159717
  impact_friction_ratio: 0.25159230604437283
  liftoff_velocity: 0.69539784993698439
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 55.4342
  max_constraint_violation: 8.67608e-06
  feasible: true
  evaluations: 986
  seconds: 0.233825
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -5.0733e-06
  constraint.eigenvalue: -0.428235
  constraint.phase_velocity: -7.20866
  constraint.torque_q31: -0.999455
  constraint.torque_q32: -0.992762
  constraint.torque_q41: -0.99912
  constraint.torque_q42: -0.997095
  constraint.normal_force: 8.67608e-06
  constraint.friction+: -0.00552598
  constraint.friction-: -0.194465
  constraint.torso: -0.895183
  constraint.clearance: -3.51581e-07
  constraint.corner_previous_front: -0.550669
  constraint.corner_current_front: -2.82776
  constraint.clearance_mid: -3.18874
  constraint.swing_descent: -5.2239
  constraint.impact_friction+: -0.728878
  constraint.impact_friction-: -0.2409
  constraint.liftoff: -0.469787
  constraint.speed_min: -0.988277
