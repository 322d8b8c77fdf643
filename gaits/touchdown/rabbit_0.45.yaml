format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28195030083678418
  theta_minus: 0.28921888993303313
bezier:
  degree: 5
  coefficients:
    q31: [-0.55437971703187405, -0.48122032348651805, -0.33952746416908242, 0.10567734347340028, -0.074529838152221056, 0.056001828432089812]
    q32: [0.056001828432089812, 0.10244240722946352, -0.26548202101353635, -0.89600821854663504, -0.75874596777158276, -0.55437971703187405]
    q41: [0.14794172220075089, 0.25276780060699522, 0.13884254084847678, 4.7066576854267275e-22, 1.732943383298593e-21, 0.069517012812457757]
    q42: [0.069517012812457757, 0.20001109378929893, 1.2669264311213018, 1.4409598744331997, 0.22515567769697764, 0.14794172220075089]
properties:
  dtheta_plus: 1.0325230811116322
  step_length: 0.44999999999999996
  step_duration: 0.97709732671331762
  speed: 0.46054777522897766
  max_abs_torque: 42.773859757894151
  min_normal_force_mg: 0.59826118263655004
  max_friction_ratio: 0.60000040349777983
  swing_clearance_mid: 0.086815370046105234
  cost_of_transport: 0.12391798778186162
  torque_cost: 431.94549056883369
  zero_dynamics_eigenvalue: 0.63244242020851094
  impact_friction_ratio: 0.20191320606243199
  liftoff_velocity: 0.42482973393143031
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --touchdown-forward 0 --out gaits/touchdown (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 2431fc5
  date: 2026-12-22T10:09:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 431.945
  max_constraint_violation: 6.72385e-07
  feasible: true
  evaluations: 5473
  seconds: 1.11609
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -6.72385e-07
  constraint.eigenvalue: -0.267558
  constraint.phase_velocity: -2.21387
  constraint.torque_q31: -0.918684
  constraint.torque_q32: -0.968707
  constraint.torque_q41: -0.976526
  constraint.torque_q42: -0.958867
  constraint.normal_force: -0.398261
  constraint.friction+: 5.52641e-07
  constraint.friction-: -0.294452
  constraint.clearance: -0.0148012
  constraint.clearance_mid: -0.736307
  constraint.swing_descent: -3.78212
  constraint.touchdown_forward: -3.38237e-07
  constraint.impact_friction+: -0.78605
  constraint.impact_friction-: -0.390212
  constraint.liftoff: -0.304793
