format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.39312096724760326
  theta_minus: 0.38071406187694395
bezier:
  degree: 5
  coefficients:
    q31: [-0.69933519517870846, -0.59697755864858504, -0.095610125542658339, -0.28246196488326242, -0.51106811647922001, 0.023891534956366783]
    q32: [0.023891534956366783, 0.47664537139350438, 0.96246618166353548, -1.46933485189691, -1.1935386413516584, -0.69933519517870846]
    q41: [0.17274335425920606, 0.38007049350981137, 2.5013703199125611e-16, 2.0392340122124792e-16, 0.712155643856201, 0.26543114690700098]
    q42: [0.26543114690700098, -0.24714003784434802, 4.9824669469960511e-17, 1.7026190539529285, 0.84481392709825587, 0.17274335425920606]
properties:
  dtheta_plus: 1.7148891494333232
  step_length: 0.49499999999999994
  step_duration: 0.80647414621328717
  speed: 0.61378285010650291
  max_abs_torque: 49.027760851332687
  min_normal_force_mg: 0.8742195766688261
  max_friction_ratio: 0.37302988190792197
  swing_clearance_mid: 0.052016362873867017
  cost_of_transport: 0.2153339230032891
  torque_cost: 598.98588133570956
  zero_dynamics_eigenvalue: 0.67781195828708485
  impact_friction_ratio: 0.39435008812190525
  liftoff_velocity: 0.44545159657129896
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.33 m) (step 0.495 m, degree 5, started from the neighbouring load's rabbit_0.49.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 598.982
  max_constraint_violation: 4.44557e-06
  feasible: true
  evaluations: 529
  seconds: 0.185869
  nlopt_status: 3
  settings.step_length: 0.495
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.041
  settings.clearance_floor: 0.049
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -4.44557e-06
  constraint.eigenvalue: -0.222188
  constraint.phase_velocity: -6.76448
  constraint.torque_q31: -0.893166
  constraint.torque_q32: -0.981631
  constraint.torque_q41: -0.967541
  constraint.torque_q42: -0.994013
  constraint.normal_force: -0.674217
  constraint.friction+: -0.198422
  constraint.friction-: -0.299518
  constraint.clearance: 4.53602e-07
  constraint.clearance_mid: -0.268692
  constraint.swing_descent: -1.7564
  constraint.impact_friction+: -0.925022
  constraint.impact_friction-: -0.191312
  constraint.liftoff: -0.165335
