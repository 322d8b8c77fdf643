format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26907296596767238
  theta_minus: 0.57919471173264159
bezier:
  degree: 5
  coefficients:
    q31: [-0.34841524641069832, -0.17902332568115872, 0.08153924933029888, 0.06058514959894408, 0.29089803312355195, 0.55140548812122858]
    q32: [0.55140548812122858, 0.45289908894801317, 0.50262165092908906, -0.94441791188453317, -0.84360073214621334, -0.34841524641069832]
    q41: [0.1359727307253189, -0.0042655819965713715, 0, 8.6798642478700359e-18, 2.0752307207730358e-19, 0.032866617062093054]
    q42: [0.032866617062093054, 0.33765316252796146, 0.40672316541678727, 1.8, 1.3474182163779631, 0.1359727307253189]
properties:
  dtheta_plus: 1.0721965815550674
  step_length: 0.65000000000000002
  step_height: -0.10000000000000001
  step_duration: 0.88600085285018926
  speed: 0.73363360532781141
  max_abs_torque: 27.271506692917988
  min_normal_force_mg: 0.44730027916666804
  max_friction_ratio: 0.50001445770383679
  swing_clearance_mid: 0.12872435337738808
  cost_of_transport: 0.18058984424936816
  torque_cost: 203.46555459103124
  zero_dynamics_eigenvalue: 0.35712668271265668
  impact_friction_ratio: 0.35609585771387531
  liftoff_velocity: 0.60515870818833717
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 203.464
  max_constraint_violation: 6.19231e-06
  feasible: true
  evaluations: 4097
  seconds: 0.69901
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.1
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
  constraint.periodicity: -5.37155e-06
  constraint.eigenvalue: -0.542873
  constraint.phase_velocity: -8.56098
  constraint.torque_q31: -0.982139
  constraint.torque_q32: -0.989293
  constraint.torque_q41: -0.999075
  constraint.torque_q42: -0.966945
  constraint.normal_force: -0.24787
  constraint.friction+: 6.19231e-06
  constraint.friction-: -0.433087
  constraint.torso: -0.831317
  constraint.clearance: 6.78824e-07
  constraint.corner_previous_front: -0.2113
  constraint.corner_current_front: -1.89242
  constraint.clearance_mid: -1.57449
  constraint.swing_descent: -2.53519
  constraint.impact_friction+: -0.806488
  constraint.impact_friction-: -0.135565
  constraint.liftoff: -0.249694
  constraint.speed_min: -1.44547
