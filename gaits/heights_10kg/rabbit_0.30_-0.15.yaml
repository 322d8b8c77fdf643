format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.076144142386398841
  theta_minus: 0.35456558007644218
bezier:
  degree: 5
  coefficients:
    q31: [-0.015359117467012171, 0.16803443013494834, -0.026242981713955948, 0.20191067377877447, 0.034460744240217174, -0.057669816051242981]
    q32: [-0.057669816051242981, -0.20377071279376507, -0.824662416448256, -0.387554900048801, -0.23051267136722589, -0.015359117467012171]
    q41: [0.11949326176129835, -0.12454626656728554, 4.1335313705128263e-17, 0.26280114989169628, 0.73538802171316242, 1.0655341038554418]
    q42: [1.0655341038554418, 1.4457604672995439, 1.8, 1.6084254539814351, 0.89970004135248405, 0.11949326176129835]
properties:
  dtheta_plus: 0.5709177628317903
  step_length: 0.30000000000000004
  step_height: -0.14999999999999999
  step_duration: 0.61377074307526291
  speed: 0.48878185117926498
  max_abs_torque: 18.751216053514529
  min_normal_force_mg: 0.19955442932517894
  max_friction_ratio: 0.20516623476625928
  swing_clearance_mid: 0.20992506547273182
  cost_of_transport: 0.3488066003924829
  torque_cost: 238.93314865779911
  zero_dynamics_eigenvalue: 0.27746427934807616
  impact_friction_ratio: 0.13133018084344261
  liftoff_velocity: 0.66240069214373576
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.3 m, height -0.15 m, degree 5, started from rabbit_0.30_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 238.933
  max_constraint_violation: 2.56033e-06
  feasible: true
  evaluations: 4199
  seconds: 1.14015
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: 3.71725e-07
  constraint.eigenvalue: -0.622536
  constraint.phase_velocity: -3.51023
  constraint.torque_q31: -0.996258
  constraint.torque_q32: -0.994722
  constraint.torque_q41: -0.991369
  constraint.torque_q42: -0.984373
  constraint.normal_force: 2.56033e-06
  constraint.friction+: -0.0957386
  constraint.friction-: -0.0789293
  constraint.clearance: -1.05189e-09
  constraint.corner_previous_front: -0.190791
  constraint.corner_current_front: -2.72554
  constraint.clearance_mid: -3.1985
  constraint.swing_descent: -9.71106
  constraint.impact_friction+: -0.625955
  constraint.impact_friction-: -0.365531
  constraint.liftoff: -0.408818
