format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11440897183586016
  theta_minus: 0.35755154464249317
bezier:
  degree: 5
  coefficients:
    q31: [-0.067889744700124988, 0.11813629710424528, 0.10730927199174463, 0.28488521576173209, 0.13997132414572977, 0.081477850059015311]
    q32: [0.081477850059015311, -0.051251079346839534, -0.48539121845824329, -0.55578068638769595, -0.27531427936258013, -0.067889744700124988]
    q41: [0.13625501730125605, -0.060140007821763236, 0, 0, 0.46694470534423355, 0.78144086073968211]
    q42: [0.78144086073968211, 1.1771468472892712, 1.8, 1.8, 0.81941164854451898, 0.13625501730125605]
properties:
  dtheta_plus: 0.7638495637227094
  step_length: 0.34999999999999992
  step_height: -0.10000000000000001
  step_duration: 0.60091486060406185
  speed: 0.58244523966035222
  max_abs_torque: 16.305469508079199
  min_normal_force_mg: 0.20000010569083954
  max_friction_ratio: 0.31832566367943366
  swing_clearance_mid: 0.22000129878238198
  cost_of_transport: 0.15973108311730946
  torque_cost: 81.113426801339543
  zero_dynamics_eigenvalue: 0.34375537217084035
  impact_friction_ratio: 0.21135495168084978
  liftoff_velocity: 0.71974871333374968
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 81.1127
  max_constraint_violation: 8.36731e-06
  feasible: true
  evaluations: 834
  seconds: 0.130978
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -8.36731e-06
  constraint.eigenvalue: -0.556245
  constraint.phase_velocity: -6.9556
  constraint.torque_q31: -0.998288
  constraint.torque_q32: -0.997417
  constraint.torque_q41: -0.988184
  constraint.torque_q42: -0.996541
  constraint.normal_force: 2.42131e-06
  constraint.friction+: -0.0780576
  constraint.friction-: -0.16194
  constraint.clearance: -4.22119e-07
  constraint.corner_previous_front: -0.302804
  constraint.corner_current_front: -2.84923
  constraint.clearance_mid: -3.40003
  constraint.swing_descent: -6.96435
  constraint.impact_friction+: -0.793818
  constraint.impact_friction-: -0.380245
  constraint.liftoff: -0.43996
