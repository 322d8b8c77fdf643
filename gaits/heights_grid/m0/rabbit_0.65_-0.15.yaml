format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20406979846688172
  theta_minus: 0.65885639501194748
bezier:
  degree: 5
  coefficients:
    q31: [-0.25440956107945673, -0.057822845673809631, 0.18514028379491401, 0.28616126251529339, 0.47705891764575498, 0.61552188610285929]
    q32: [0.61552188610285929, 0.48620648074578554, 0.027683528673697957, -0.65629975668658069, -0.59285176645032645, -0.25440956107945673]
    q41: [0.1629594852958656, 0.036424609424926563, 3.3957299375139329e-16, 1.3472642348045401e-15, 0.014220094741849175, 0.14894897788889194]
    q42: [0.14894897788889194, 0.56368194084601164, 1.8, 1.7999999999999998, 1.2632668445308273, 0.1629594852958656]
properties:
  dtheta_plus: 1.3083563276894155
  step_length: 0.65000000000000013
  step_height: -0.14999999999999999
  step_duration: 0.64560437558292516
  speed: 1.0068085418614241
  max_abs_torque: 25.041149537021667
  min_normal_force_mg: 0.20000731516116352
  max_friction_ratio: 0.50004629014763446
  swing_clearance_mid: 0.24781170868806526
  cost_of_transport: 0.14670321926548943
  torque_cost: 97.600738673598158
  zero_dynamics_eigenvalue: 0.32833904719128115
  impact_friction_ratio: 0.35681848303480257
  liftoff_velocity: 0.75036416953655283
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 97.6008
  max_constraint_violation: 9.36827e-06
  feasible: true
  evaluations: 579
  seconds: 0.141914
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: 1.4077e-06
  constraint.eigenvalue: -0.571661
  constraint.phase_velocity: -23.0463
  constraint.torque_q31: -0.993003
  constraint.torque_q32: -0.995872
  constraint.torque_q41: -0.999254
  constraint.torque_q42: -0.972131
  constraint.normal_force: -7.58719e-06
  constraint.friction+: 9.36827e-06
  constraint.friction-: -0.200017
  constraint.torso: -0.9481
  constraint.clearance: 7.35072e-07
  constraint.corner_previous_front: -0.210974
  constraint.corner_current_front: -3.54408
  constraint.clearance_mid: -3.95623
  constraint.swing_descent: -3.80691
  constraint.impact_friction+: -0.806985
  constraint.impact_friction-: -0.134854
  constraint.liftoff: -0.283597
  constraint.speed_min: -2.35602
