format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.23987596839982253
  theta_minus: 0.26458463458447817
bezier:
  degree: 5
  coefficients:
    q31: [-0.42623667651070873, -0.22717258538033233, 0.00020511859474499347, -0.025409378148208719, 0.05229730244091968, 0.18106095316131388]
    q32: [0.18106095316131388, 0.17468801151612282, 0.50110505356586033, -1.0133251624475521, -0.88973234863332806, -0.42623667651070873]
    q41: [0.23021862656936315, 0.076001223901910081, 0, 0, 6.6351773568174017e-17, 0.041768051856446636]
    q42: [0.041768051856446636, 0.23112565927716108, 0.13616630366966881, 1.8, 1.2359655781274954, 0.23021862656936315]
properties:
  dtheta_plus: 1.0166219158021714
  step_length: 0.32833333333333337
  step_duration: 0.84157321594894907
  speed: 0.3901423276204295
  max_abs_torque: 13.900421537772946
  min_normal_force_mg: 0.7836440673453271
  max_friction_ratio: 0.36065256960834186
  swing_clearance_mid: 0.072584025575564093
  cost_of_transport: 0.11389413991833483
  torque_cost: 103.93790939580572
  zero_dynamics_eigenvalue: 0.66225394711252172
  impact_friction_ratio: 0.27183238528147435
  liftoff_velocity: 0.37192671565085156
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.5 m) (step 0.328333 m, degree 5, started from the neighbouring load's rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 103.937
  max_constraint_violation: 4.94062e-06
  feasible: true
  evaluations: 553
  seconds: 0.183261
  nlopt_status: 3
  settings.step_length: 0.328333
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
  constraint.periodicity: -4.94062e-06
  constraint.eigenvalue: -0.237746
  constraint.phase_velocity: -2.22207
  constraint.torque_q31: -0.993313
  constraint.torque_q32: -0.991412
  constraint.torque_q41: -0.997375
  constraint.torque_q42: -0.997167
  constraint.normal_force: -0.583642
  constraint.friction+: -0.187562
  constraint.friction-: -0.431609
  constraint.clearance: -3.98723e-07
  constraint.clearance_mid: -0.770342
  constraint.swing_descent: -3.00877
  constraint.impact_friction+: -0.841303
  constraint.impact_friction-: -0.316676
  constraint.liftoff: -0.246443
