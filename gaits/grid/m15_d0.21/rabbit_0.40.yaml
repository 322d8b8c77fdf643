format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23887841057722606
  theta_minus: 0.26852062142766603
bezier:
  degree: 5
  coefficients:
    q31: [-0.44713718809964176, -0.25028629713759443, -0.077897145528251194, 0.062455258165951121, 0.017601385331064649, 0.16513863450298488]
    q32: [0.16513863450298488, 0.20769822773164759, 0.29639545213884472, -0.77759982160534125, -0.85490280946890029, -0.44713718809964176]
    q41: [0.2510608530192881, 0.076713845293514216, 1.0486571369297281e-17, 7.501750422730592e-18, 3.251876965501201e-16, 0.041307271823818943]
    q42: [0.041307271823818943, 0.14403938660124563, 0.28225104348316749, 1.8, 1.1794292470389307, 0.2510608530192881]
properties:
  dtheta_plus: 0.91690700390739455
  step_length: 0.40000000000000002
  step_duration: 0.93079246785941405
  speed: 0.42974133742175447
  max_abs_torque: 20.928548883749095
  min_normal_force_mg: 1.0024026699424469
  max_friction_ratio: 0.35674021737676009
  swing_clearance_mid: 0.092473102061155388
  cost_of_transport: 0.15592207258133167
  torque_cost: 217.46053123919751
  zero_dynamics_eigenvalue: 0.68007415773680202
  impact_friction_ratio: 0.34537680078620725
  liftoff_velocity: 0.42060610057962899
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.21 m) (step 0.4 m, degree 5, started from the neighbouring load's rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 217.459
  max_constraint_violation: 2.93847e-06
  feasible: true
  evaluations: 569
  seconds: 0.271874
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.93847e-06
  constraint.eigenvalue: -0.219926
  constraint.phase_velocity: -1.98742
  constraint.torque_q31: -0.980533
  constraint.torque_q32: -0.983766
  constraint.torque_q41: -0.994625
  constraint.torque_q42: -0.990903
  constraint.normal_force: -0.802401
  constraint.friction+: -0.243843
  constraint.friction-: -0.49709
  constraint.clearance: -3.82753e-07
  constraint.clearance_mid: -0.849462
  constraint.swing_descent: -3.32716
  constraint.impact_friction+: -0.893582
  constraint.impact_friction-: -0.240673
  constraint.liftoff: -0.327799
