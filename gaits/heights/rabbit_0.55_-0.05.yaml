format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25667199302188859
  theta_minus: 0.45024192794062201
bezier:
  degree: 5
  coefficients:
    q31: [-0.40700536355103428, -0.22651865065024407, -0.042772394690984893, 0.1575962577455215, 0.21796699578847128, 0.36668475646722587]
    q32: [0.36668475646722587, 0.35540913601666224, -0.029532050818552449, -0.73307342567054912, -0.74205660529222861, -0.40700536355103428]
    q41: [0.20189053452197031, 0.082643170022888832, 0, 1.6247440587993445e-16, 1.27479191890265e-17, 0.068338136410471234]
    q42: [0.068338136410471234, 0.26793057233880796, 1.505960793207417, 1.8, 1.1516301485977547, 0.20189053452197031]
properties:
  dtheta_plus: 1.1893605031174901
  step_length: 0.55000000000000004
  step_height: -0.050000000000000003
  step_duration: 0.76657559462750935
  speed: 0.7174765331098929
  max_abs_torque: 16.645298620834488
  min_normal_force_mg: 0.48193424395178142
  max_friction_ratio: 0.60001388153127722
  swing_clearance_mid: 0.19772540636530328
  cost_of_transport: 0.11699038755060802
  torque_cost: 97.704788556152067
  zero_dynamics_eigenvalue: 0.48755866488425831
  impact_friction_ratio: 0.43298999376134722
  liftoff_velocity: 0.61925063809250769
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 97.7038
  max_constraint_violation: 7.11857e-06
  feasible: true
  evaluations: 512
  seconds: 0.0883401
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -5.76906e-06
  constraint.eigenvalue: -0.412441
  constraint.phase_velocity: -9.58824
  constraint.torque_q31: -0.987686
  constraint.torque_q32: -0.99651
  constraint.torque_q41: -0.996322
  constraint.torque_q42: -0.98986
  constraint.normal_force: -0.281933
  constraint.friction+: 7.11857e-06
  constraint.friction-: -0.330762
  constraint.clearance: 4.55078e-07
  constraint.corner_previous_front: -0.683781
  constraint.corner_current_front: -2.76067
  constraint.clearance_mid: -2.95451
  constraint.swing_descent: -2.56663
  constraint.impact_friction+: -0.947944
  constraint.impact_friction-: -0.15326
  constraint.liftoff: -0.322938
