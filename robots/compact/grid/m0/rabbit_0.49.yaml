format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.38749928536246858
  theta_minus: 0.38753661780502491
bezier:
  degree: 5
  coefficients:
    q31: [-0.84527004588262677, -0.77331147850723247, -0.2759065008526817, -0.26256890402213201, -0.53993235892566704, -0.070099807675845227]
    q32: [-0.070099807675845227, 0.31148659549673691, 0.35210225026807151, -1.0195975190871354, -1.3444231796620068, -0.84527004588262677]
    q41: [0.24873231393208889, 0.4494631052508653, 1.6940658945086007e-20, 8.4703294725430034e-21, 0.6504382924677099, 0.24848635034437608]
    q42: [0.24848635034437608, -0.19283853351978783, 0.9729117940691282, 0.9740893283903389, 1.2087159866345369, 0.24873231393208889]
properties:
  dtheta_plus: 1.5813216886772161
  step_length: 0.49499999999999988
  step_duration: 0.82421300253062413
  speed: 0.60057290831396204
  max_abs_torque: 35.88411739425532
  min_normal_force_mg: 0.634412584159326
  max_friction_ratio: 0.37305157024412461
  swing_clearance_mid: 0.079563343709716405
  cost_of_transport: 0.16841206224532185
  torque_cost: 398.21986752388602
  zero_dynamics_eigenvalue: 0.60478590957195133
  impact_friction_ratio: 0.41709130185225263
  liftoff_velocity: 0.43312831645595073
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 0 kg at 0 m) (step 0.495 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 398.216
  max_constraint_violation: 6.76216e-06
  feasible: true
  evaluations: 3401
  seconds: 1.1245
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
  constraint.periodicity: -6.76216e-06
  constraint.eigenvalue: -0.295214
  constraint.phase_velocity: -7.06714
  constraint.torque_q31: -0.942769
  constraint.torque_q32: -0.981632
  constraint.torque_q41: -0.988137
  constraint.torque_q42: -0.99092
  constraint.normal_force: -0.43441
  constraint.friction+: -0.145224
  constraint.friction-: -0.250735
  constraint.clearance: -2.12307e-06
  constraint.clearance_mid: -0.940569
  constraint.swing_descent: -1.3245
  constraint.impact_friction+: -0.938712
  constraint.impact_friction-: -0.168813
  constraint.liftoff: -0.178622
