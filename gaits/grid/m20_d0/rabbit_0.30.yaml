format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17523937070413173
  theta_minus: 0.20416188985897249
bezier:
  degree: 5
  coefficients:
    q31: [-0.33037549060624993, -0.067949469419623154, 0.006545519457901351, 0.045400498659459866, 0.064319824791561397, 0.10224113943836935]
    q32: [0.10224113943836935, 0.096202142317248565, -0.33439476662048079, -0.81800341369381813, -0.77969504041245763, -0.33037549060624993]
    q41: [0.26114227333786771, -0.060595014365612321, 1.6217887887177326e-16, 8.4508919204292447e-16, 0, 0.15471153437483753]
    q42: [0.15471153437483753, 0.34193793901243841, 1.7999999999999985, 1.7999999999999992, 1.3784639341692413, 0.26114227333786771]
properties:
  dtheta_plus: 0.79374352640367485
  step_length: 0.30000000000000004
  step_duration: 0.75630949403156833
  speed: 0.39666300947886562
  max_abs_torque: 21.152055070046821
  min_normal_force_mg: 0.81229818759493944
  max_friction_ratio: 0.26700855221107417
  swing_clearance_mid: 0.20635848092483072
  cost_of_transport: 0.2006938056017018
  torque_cost: 129.35742356159949
  zero_dynamics_eigenvalue: 0.72014339181728337
  impact_friction_ratio: 0.26612145238057611
  liftoff_velocity: 0.44634411001579272
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0 m) (step 0.3 m, degree 5, started from the neighbouring load's rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 129.357
  max_constraint_violation: 3.00373e-07
  feasible: true
  evaluations: 539
  seconds: 0.245606
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 1.24813e-07
  constraint.eigenvalue: -0.179857
  constraint.phase_velocity: -2.18168
  constraint.torque_q31: -0.993998
  constraint.torque_q32: -0.996948
  constraint.torque_q41: -0.998689
  constraint.torque_q42: -0.980115
  constraint.normal_force: -0.612298
  constraint.friction+: -0.429735
  constraint.friction-: -0.432337
  constraint.clearance: 3.00373e-07
  constraint.clearance_mid: -3.12717
  constraint.swing_descent: -6.07486
  constraint.impact_friction+: -0.83699
  constraint.impact_friction-: -0.322649
  constraint.liftoff: -0.463767
