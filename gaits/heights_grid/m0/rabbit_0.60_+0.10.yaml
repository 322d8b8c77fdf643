format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.41294812040514528
  theta_minus: 0.41761936135286026
bezier:
  degree: 5
  coefficients:
    q31: [-1.2426990412708545, -2.0950803150244317, -0.48281976258925385, 0.58418115671536586, 0.48528249869522511, 0.066794962940397828]
    q32: [0.066794962940397828, -0.63392007580072551, 0.86047415096469748, -1.5, -1.266451155081707, -1.2426990412708545]
    q41: [1.0716138734277294, 1.5288562319218055, 0, 0.041095652526272411, 2.6966087969228702e-22, 0.11376082852123574]
    q42: [0.11376082852123574, 0.30526843528192465, 1.8, 1.7792575414030543, 1.8, 1.0716138734277294]
properties:
  dtheta_plus: 0.71878833175063239
  step_length: 0.59999999999999987
  step_height: 0.10000000000000001
  step_duration: 1.2906819410096853
  speed: 0.46487053156614783
  max_abs_torque: 91.734670462720104
  min_normal_force_mg: 0.68911936287999442
  max_friction_ratio: 0.41166658124994215
  swing_clearance_mid: 0.23265561489130004
  cost_of_transport: 0.53376623800711154
  torque_cost: 4308.250328229391
  zero_dynamics_eigenvalue: 0.39212174437516106
  impact_friction_ratio: 0.020678988986988622
  liftoff_velocity: 0.10476811801528341
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4308.25
  max_constraint_violation: 2.32545e-06
  feasible: true
  evaluations: 3519
  seconds: 0.87515
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.1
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
  constraint.periodicity: 5.6802e-08
  constraint.eigenvalue: -0.507878
  constraint.phase_velocity: -2.22711
  constraint.torque_q31: -0.851598
  constraint.torque_q32: -0.854868
  constraint.torque_q41: -0.62658
  constraint.torque_q42: -0.978888
  constraint.normal_force: -0.489119
  constraint.friction+: -0.135792
  constraint.friction-: -0.121255
  constraint.torso: 2.32545e-06
  constraint.clearance: -1.47346e-08
  constraint.corner_current_back: -4.24025
  constraint.corner_target_near: -1.34989
  constraint.clearance_mid: -3.65311
  constraint.swing_descent: -13.6959
  constraint.impact_friction+: -0.520568
  constraint.impact_friction-: -0.479219
  constraint.liftoff: -0.104188
  constraint.speed_min: -0.549567
