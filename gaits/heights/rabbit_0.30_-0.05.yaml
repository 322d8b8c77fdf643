format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12223856828026781
  theta_minus: 0.26691229887983825
bezier:
  degree: 5
  coefficients:
    q31: [-0.13418970740137415, 0.060610508091132553, 0.1097954922204526, 0.10682114722139489, 0.11282705506160215, 0.05397743508943266]
    q32: [0.05397743508943266, -0.071313419658700847, -0.43260165622704638, -0.71749501504191415, -0.36579660553842996, -0.13418970740137415]
    q41: [0.15891531156696645, -0.047771310711320791, 0, 1.7309899135639877e-17, 0.24680243372598293, 0.56088276090556499]
    q42: [0.56088276090556499, 0.96255237334229715, 1.8, 1.6508359243926665, 0.80704412800084468, 0.15891531156696645]
properties:
  dtheta_plus: 0.77234871328257215
  step_length: 0.30000000000000004
  step_height: -0.050000000000000003
  step_duration: 0.56316935330545592
  speed: 0.5326994415430909
  max_abs_torque: 11.541769155681488
  min_normal_force_mg: 0.1999957536855701
  max_friction_ratio: 0.38186539572051897
  swing_clearance_mid: 0.19375161782832562
  cost_of_transport: 0.12070353080592139
  torque_cost: 48.226578093049625
  zero_dynamics_eigenvalue: 0.45908047447034472
  impact_friction_ratio: 0.23043734914906641
  liftoff_velocity: 0.68998914738658335
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.3 m, height -0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 48.2263
  max_constraint_violation: 7.22701e-06
  feasible: true
  evaluations: 1275
  seconds: 0.200187
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -6.40675e-06
  constraint.eigenvalue: -0.44092
  constraint.phase_velocity: -5.77653
  constraint.torque_q31: -0.999243
  constraint.torque_q32: -0.994079
  constraint.torque_q41: -0.999409
  constraint.torque_q42: -0.998026
  constraint.normal_force: 7.22701e-06
  constraint.friction+: -0.043625
  constraint.friction-: -0.196366
  constraint.clearance: -3.89733e-07
  constraint.corner_previous_front: -0.602789
  constraint.corner_current_front: -2.41302
  constraint.clearance_mid: -2.87503
  constraint.swing_descent: -6.55182
  constraint.impact_friction+: -0.80923
  constraint.impact_friction-: -0.360125
  constraint.liftoff: -0.528872
