format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12817290870198103
  theta_minus: 0.40690903096901154
bezier:
  degree: 5
  coefficients:
    q31: [-0.091288739282700718, 0.10548055231408153, 0.13703549927259909, 0.27648483312021593, 0.20257122430134239, 0.16958798875282893]
    q32: [0.16958798875282893, 0.045181417637044696, -0.37773540439620595, -0.59745860885240698, -0.31881779901585283, -0.091288739282700718]
    q41: [0.14094513179572785, -0.047120654125278882, 1.8532154443638032e-17, 0, 0.38842288009279169, 0.68935555506665369]
    q42: [0.68935555506665369, 1.0907471738591055, 1.8, 1.8, 0.88278341966034457, 0.14094513179572785]
properties:
  dtheta_plus: 0.88733993026391744
  step_length: 0.39999999999999991
  step_height: -0.10000000000000001
  step_duration: 0.59468831135776434
  speed: 0.67262125782620263
  max_abs_torque: 9.1905694954327259
  min_normal_force_mg: 0.19300740516239803
  max_friction_ratio: 0.36442367804155218
  swing_clearance_mid: 0.22273458281007552
  cost_of_transport: 0.14086175413405339
  torque_cost: 69.833588294319057
  zero_dynamics_eigenvalue: 0.34951713890604497
  impact_friction_ratio: 0.24069409617538057
  liftoff_velocity: 0.74624903817259614
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 69.8332
  max_constraint_violation: 6.59749e-06
  feasible: true
  evaluations: 663
  seconds: 0.103957
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.1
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
  constraint.periodicity: -6.59749e-06
  constraint.eigenvalue: -0.550483
  constraint.phase_velocity: -9.82023
  constraint.torque_q31: -0.998728
  constraint.torque_q32: -0.996428
  constraint.torque_q41: -0.997196
  constraint.torque_q42: -0.99625
  constraint.normal_force: 3.40234e-06
  constraint.friction+: -0.0645736
  constraint.friction-: -0.168572
  constraint.clearance: -1.14189e-07
  constraint.corner_previous_front: -0.27808
  constraint.corner_current_front: -3.02865
  constraint.clearance_mid: -3.45469
  constraint.swing_descent: -5.94022
  constraint.impact_friction+: -0.817351
  constraint.impact_friction-: -0.349329
  constraint.liftoff: -0.407779
