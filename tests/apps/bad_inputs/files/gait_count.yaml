format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27208761737913451
  theta_minus: 0.30079921844090041
bezier:
  degree: 5
  coefficients:
    q31: [-0.52462115115387964, -0.25114105578383855, -0.13761724593249791, -0.088489559222850692, 0.037925423148415294]
    q32: [0.037925423148415294, 0.059728510932993403, -0.16364528454047239, -0.68799965902737314, -0.92175973219052321, -0.63778421765969373]
    q41: [0.26681367434053627, 0.24913786925058287, 2.541098841762901e-21, 0.14993188801546958, 4.2351647362715017e-22, 0.061168064364388069]
    q42: [0.061168064364388069, 0.19275873380151673, 1.1635226458085615, 1.0867447801987069, 0.95555695850708211, 0.26681367434053627]
properties:
  dtheta_plus: 1.0337357059937207
  step_length: 0.44999999999999996
  step_duration: 0.83240262295002321
  speed: 0.54060377465559428
  max_abs_torque: 22.750615762399516
  min_normal_force_mg: 0.57892035605227843
  max_friction_ratio: 0.51286699426656857
  swing_clearance_mid: 0.096280709620350735
  cost_of_transport: 0.10945229928294156
  torque_cost: 244.64313172252108
  zero_dynamics_eigenvalue: 0.61418441377091892
  impact_friction_ratio: 0.43189602767279045
  liftoff_velocity: 0.45147019289794094
provenance:
  command: rcbf gait optimize --step-length 0.45 --degree 5 --out gaits/rabbit_0.45.yaml
  rcbf_version: 0.1.0
  git: c93301f-dirty
  date: 2026-12-13T12:17:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 244.642
  max_constraint_violation: 3.2015e-06
  feasible: true
  evaluations: 4201
  seconds: 2.98128
  nlopt_status: 3
  settings.step_length: 0.45
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.02
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.2015e-06
  constraint.eigenvalue: -0.285816
  constraint.phase_velocity: -4.46399
  constraint.torque_q31: -0.976996
  constraint.torque_q32: -0.991726
  constraint.torque_q41: -0.988306
  constraint.torque_q42: -0.990917
  constraint.normal_force: -0.378919
  constraint.friction+: -0.0504422
  constraint.friction-: -0.359169
  constraint.clearance: -0.121247
  constraint.clearance_mid: -0.925614
  constraint.swing_descent: -6.19989
  constraint.impact_friction+: -0.947318
  constraint.impact_friction-: -0.154326
  constraint.liftoff: -0.311732
