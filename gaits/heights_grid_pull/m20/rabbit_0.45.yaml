format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28357173470261587
  theta_minus: 0.28698357015802339
bezier:
  degree: 5
  coefficients:
    q31: [-0.45660618628338501, -0.42180631537904456, -0.17870581505513422, 0.11337853971974865, -0.027134470167278043, 0.14581778574655355]
    q32: [0.14581778574655355, 0.18981544089185848, -0.11919382771372668, -0.92183405482665148, -0.68085735791796842, -0.45660618628338501]
    q41: [0.094638847685306865, 0.24011408100653558, 0.025042533683024715, 0, 0, 0.030901513346708327]
    q42: [0.030901513346708327, 0.13309136920309728, 1.3826547707473553, 1.3899436314888038, 0.14228157664250166, 0.094638847685306865]
properties:
  dtheta_plus: 0.91632556961148515
  step_length: 0.44999999999999996
  step_duration: 1.1589999514366152
  speed: 0.38826576260181156
  max_abs_torque: 50.301621269415804
  min_normal_force_mg: 0.97238805060863465
  max_friction_ratio: 0.50000344271739616
  swing_clearance_mid: 0.08710518565061337
  cost_of_transport: 0.13681728359548079
  torque_cost: 654.38262901380176
  zero_dynamics_eigenvalue: 0.67733015504811889
  impact_friction_ratio: 0.22284743395146406
  liftoff_velocity: 0.37336310453978705
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 654.378
  max_constraint_violation: 6.94699e-06
  feasible: true
  evaluations: 4454
  seconds: 1.08755
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -5.11472e-06
  constraint.eigenvalue: -0.22267
  constraint.phase_velocity: -0.85461
  constraint.torque_q31: -0.887542
  constraint.torque_q32: -0.980079
  constraint.torque_q41: -0.970764
  constraint.torque_q42: -0.96718
  constraint.normal_force: -0.772383
  constraint.friction+: 6.94699e-06
  constraint.friction-: -0.383721
  constraint.torso: -0.770077
  constraint.contact_pull: -0.0662909
  constraint.reach: -0.4
  constraint.clearance: 2.22243e-06
  constraint.clearance_mid: -0.742104
  constraint.swing_descent: -3.82753
  constraint.touchdown_forward: -0.791219
  constraint.impact_friction+: -0.705541
  constraint.impact_friction-: -0.270517
  constraint.liftoff: -0.276558
  constraint.speed_min: -0.294278
