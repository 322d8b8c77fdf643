format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30336178514295498
  theta_minus: 0.33582090586050573
bezier:
  degree: 5
  coefficients:
    q31: [-0.82959711221330168, -0.73924733875982584, -0.39063309514217681, 0.0079257493433612883, -0.20029530294204631, -0.05944477537796905]
    q32: [-0.05944477537796905, -0.069243869522702464, 0.21082282916894945, -0.84962831182406928, -1.251775413358486, -0.82959711221330168]
    q41: [0.29442092985987095, 0.25448657517961309, 1.0673280638853081e-16, 0, 0, 0.032481638196127129]
    q42: [0.032481638196127129, 0.14572928390387435, 2.5751888466666935e-20, 1.8, 1.3567719594608281, 0.29442092985987095]
properties:
  dtheta_plus: 1.0319605762000388
  step_length: 0.49999999999999994
  step_duration: 0.96775561110148911
  speed: 0.51665936550954772
  max_abs_torque: 33.977296423710911
  min_normal_force_mg: 0.84684240913617004
  max_friction_ratio: 0.49727941615167731
  swing_clearance_mid: 0.087819978549199595
  cost_of_transport: 0.16950734806933843
  torque_cost: 401.86419670171745
  zero_dynamics_eigenvalue: 0.55961576023189208
  impact_friction_ratio: 0.38526802307307106
  liftoff_velocity: 0.48950835703456708
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0 m) (step 0.5 m, degree 5, started from the neighbouring load's rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 401.862
  max_constraint_violation: 2.52831e-06
  feasible: true
  evaluations: 515
  seconds: 0.261591
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -2.52831e-06
  constraint.eigenvalue: -0.340384
  constraint.phase_velocity: -3.34151
  constraint.torque_q31: -0.948691
  constraint.torque_q32: -0.95695
  constraint.torque_q41: -0.987356
  constraint.torque_q42: -0.992609
  constraint.normal_force: -0.646842
  constraint.friction+: -0.0869876
  constraint.friction-: -0.4566
  constraint.clearance: -0.0592615
  constraint.clearance_mid: -0.7564
  constraint.swing_descent: -3.74811
  constraint.impact_friction+: -0.919394
  constraint.impact_friction-: -0.200375
  constraint.liftoff: -0.329985
