format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20482649153557747
  theta_minus: 0.23818253003019452
bezier:
  degree: 5
  coefficients:
    q31: [-0.36258412355138547, -0.11599994526064833, -0.0093635069323861897, 0.036251587256045416, 0.049341154028913731, 0.17076152701922878]
    q32: [0.17076152701922878, 0.20542712591037798, -0.14652253479035271, -0.82603334964420916, -0.80994002879715687, -0.36258412355138547]
    q41: [0.25616405482560123, -0.0069132068329637586, 3.0364196908523124e-18, 1.0699906085653168e-18, 7.6005138537645896e-16, 0.075490796815916708]
    q42: [0.075490796815916708, 0.20723347727165631, 1.5298862593725895, 1.7999999999999998, 1.2791113260071016, 0.25616405482560123]
properties:
  dtheta_plus: 0.8731633097422139
  step_length: 0.35000000000000003
  step_duration: 0.87199738926957526
  speed: 0.40137734849547657
  max_abs_torque: 22.868811401337855
  min_normal_force_mg: 1.0316469462247817
  max_friction_ratio: 0.30460917161185713
  swing_clearance_mid: 0.18006074925199284
  cost_of_transport: 0.18903080036628395
  torque_cost: 179.49324757781721
  zero_dynamics_eigenvalue: 0.71088367108985651
  impact_friction_ratio: 0.30341035126072702
  liftoff_velocity: 0.42737753483950769
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.21 m) (step 0.35 m, degree 5, started from the neighbouring load's rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 179.492
  max_constraint_violation: 3.0021e-06
  feasible: true
  evaluations: 605
  seconds: 0.260909
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -3.0021e-06
  constraint.eigenvalue: -0.189116
  constraint.phase_velocity: -1.76154
  constraint.torque_q31: -0.990005
  constraint.torque_q32: -0.993059
  constraint.torque_q41: -0.997919
  constraint.torque_q42: -0.976756
  constraint.normal_force: -0.831642
  constraint.friction+: -0.351546
  constraint.friction-: -0.486189
  constraint.clearance: -3.32512e-07
  constraint.clearance_mid: -2.60121
  constraint.swing_descent: -4.33354
  constraint.impact_friction+: -0.864495
  constraint.impact_friction-: -0.283814
  constraint.liftoff: -0.360961
