format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3408008891246837
  theta_minus: 0.36416090050686561
bezier:
  degree: 5
  coefficients:
    q31: [-0.73615192279343467, -0.73838770898974271, -0.096666020782483333, 0.09207148716667847, -0.12614318765546906, 0.08849361808656131]
    q32: [0.08849361808656131, -0.0030727593460659064, 0.73981180592771012, -0.77668485572692592, -1.2363024789538177, -0.73615192279343467]
    q41: [0.26286555654046817, 0.30506944578444545, 0, 0, 1.6054746073424807e-17, 0.023498054043574839]
    q42: [0.023498054043574839, 0.19681025664316931, 7.2680330185136309e-21, 1.8, 1.336963385020467, 0.26286555654046817]
properties:
  dtheta_plus: 0.91587400841022448
  step_length: 0.55000000000000004
  step_duration: 1.1969537323192727
  speed: 0.45949979949040692
  max_abs_torque: 47.962790572187245
  min_normal_force_mg: 0.67612601792197258
  max_friction_ratio: 0.59997515661380685
  swing_clearance_mid: 0.10189566903215352
  cost_of_transport: 0.2109129518855013
  torque_cost: 876.22874494074813
  zero_dynamics_eigenvalue: 0.52935579611434158
  impact_friction_ratio: 0.39636262406989226
  liftoff_velocity: 0.45112484555529181
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.21 m) (step 0.55 m, degree 5, started from the neighbouring load's rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 876.224
  max_constraint_violation: 3.82087e-06
  feasible: true
  evaluations: 444
  seconds: 0.237878
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -3.82087e-06
  constraint.eigenvalue: -0.370644
  constraint.phase_velocity: -1.42958
  constraint.torque_q31: -0.914652
  constraint.torque_q32: -0.897758
  constraint.torque_q41: -0.980613
  constraint.torque_q42: -0.988414
  constraint.normal_force: -0.476123
  constraint.friction+: -1.55734e-05
  constraint.friction-: -0.607615
  constraint.clearance: -0.110481
  constraint.clearance_mid: -1.03791
  constraint.swing_descent: -3.32105
  constraint.impact_friction+: -0.926257
  constraint.impact_friction-: -0.189309
  constraint.liftoff: -0.265282
