format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27699434879157586
  theta_minus: 0.29476230589547192
bezier:
  degree: 5
  coefficients:
    q31: [-0.49159511337629025, -0.40613886730934312, -0.30393712621571384, 0.26061159012087798, -0.00015213317433872858, 0.16938268850666832]
    q32: [0.16938268850666832, 0.19494230397022422, -0.58392057535178987, -0.55082511318537875, -0.84117586213767992, -0.49159511337629025]
    q41: [0.2060826632120355, 0.22011090539030892, 1.162253611597028e-17, 2.764367462236274e-17, 0, 0.027640368820213965]
    q42: [0.027640368820213965, 0.13362766238895935, 1.8, 1.8, 0.84911876563145394, 0.2060826632120355]
properties:
  dtheta_plus: 0.89760168515162075
  step_length: 0.4499999999999999
  step_duration: 1.1087017230319667
  speed: 0.4058801304731311
  max_abs_torque: 50.28540254792388
  min_normal_force_mg: 0.74977897662234172
  max_friction_ratio: 0.50000001896537094
  swing_clearance_mid: 0.17980742693629059
  cost_of_transport: 0.13599567643629143
  torque_cost: 541.99314993741461
  zero_dynamics_eigenvalue: 0.65858304280606661
  impact_friction_ratio: 0.31825186389899546
  liftoff_velocity: 0.37857690876309841
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 541.992
  max_constraint_violation: 1.50489e-06
  feasible: true
  evaluations: 5960
  seconds: 0.993837
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -1.50489e-06
  constraint.eigenvalue: -0.241417
  constraint.phase_velocity: -1.72892
  constraint.torque_q31: -0.939435
  constraint.torque_q32: -0.887616
  constraint.torque_q41: -0.981441
  constraint.torque_q42: -0.997332
  constraint.normal_force: -0.549777
  constraint.friction+: 9.01432e-07
  constraint.friction-: -0.43579
  constraint.torso: -0.775334
  constraint.clearance: 2.43651e-11
  constraint.clearance_mid: -2.59615
  constraint.swing_descent: -2.783
  constraint.impact_friction+: -0.779718
  constraint.impact_friction-: -0.173189
  constraint.liftoff: -0.277062
  constraint.speed_min: -0.352948
