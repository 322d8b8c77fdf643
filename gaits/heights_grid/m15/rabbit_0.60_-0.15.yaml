format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17568186292551319
  theta_minus: 0.62649124265077627
bezier:
  degree: 5
  coefficients:
    q31: [-0.17149748961814648, 0.062234542845865992, 0.10470298673680653, 0.22278519367720553, 0.37637636952540515, 0.50058250355094558]
    q32: [0.50058250355094558, 0.38395038260622094, -0.22283850171507438, -0.77756377105249541, -0.56625539625850452, -0.17149748961814648]
    q41: [0.12343970881925294, -0.050373869080978143, 1.0002310318638573e-16, 0, 0.19133058586116242, 0.38362593363364778]
    q42: [0.38362593363364778, 0.80774002857167493, 1.8, 1.7999999999999996, 1.2619717179903889, 0.12343970881925294]
properties:
  dtheta_plus: 1.2193506480415066
  step_length: 0.59999999999999998
  step_height: -0.14999999999999999
  step_duration: 0.62205969055673827
  speed: 0.96453766271690899
  max_abs_torque: 35.331477174848622
  min_normal_force_mg: 0.1937493996545703
  max_friction_ratio: 0.43810351014644666
  swing_clearance_mid: 0.23794261223176158
  cost_of_transport: 0.18971728217961395
  torque_cost: 117.12057379774947
  zero_dynamics_eigenvalue: 0.32129411319472911
  impact_friction_ratio: 0.26697528532846626
  liftoff_velocity: 0.7829475995730758
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 117.12
  max_constraint_violation: 8.11737e-06
  feasible: true
  evaluations: 493
  seconds: 0.15523
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.15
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
  constraint.periodicity: -6.94827e-06
  constraint.eigenvalue: -0.578706
  constraint.phase_velocity: -19.9997
  constraint.torque_q31: -0.996131
  constraint.torque_q32: -0.99333
  constraint.torque_q41: -0.997915
  constraint.torque_q42: -0.944519
  constraint.normal_force: 8.11737e-06
  constraint.friction+: -0.0159673
  constraint.friction-: -0.1557
  constraint.torso: -0.89016
  constraint.clearance: -3.4904e-07
  constraint.corner_previous_front: -0.125015
  constraint.corner_current_front: -3.69614
  constraint.clearance_mid: -3.75885
  constraint.swing_descent: -4.02956
  constraint.impact_friction+: -0.741021
  constraint.impact_friction-: -0.225139
  constraint.liftoff: -0.294381
  constraint.speed_min: -2.21514
