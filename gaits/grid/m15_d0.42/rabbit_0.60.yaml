format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37399543229965748
  theta_minus: 0.39886413844687446
bezier:
  degree: 5
  coefficients:
    q31: [-0.76070180137132004, -0.89895274782646428, -0.018480435087177099, -0.043276050971822744, -0.073347785739250632, 0.14535923606267512]
    q32: [0.14535923606267512, 0.0022133692762152379, 1.0141726500524044, -0.92710253866969949, -1.2034604420588246, -0.76070180137132004]
    q41: [0.28462633942028714, 0.54669089931590531, 1.9895469585571988e-17, 2.3075494246369085e-16, 0, 0.018223406045360595]
    q42: [0.018223406045360595, 0.2528898422774305, 6.5263344904111569e-16, 1.8, 1.2892371884670608, 0.28462633942028714]
properties:
  dtheta_plus: 0.83556351844413557
  step_length: 0.59999999999999998
  step_duration: 1.2194528970527223
  speed: 0.49202392437635856
  max_abs_torque: 56.120437053917108
  min_normal_force_mg: 0.47964544234907691
  max_friction_ratio: 0.59995930613301951
  swing_clearance_mid: 0.11723414435433799
  cost_of_transport: 0.22303889945666935
  torque_cost: 1305.0537633107956
  zero_dynamics_eigenvalue: 0.48344212694524002
  impact_friction_ratio: 0.4477264681945668
  liftoff_velocity: 0.3995560701448278
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.42 m) (step 0.6 m, degree 5, started from the neighbouring load's rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1305.05
  max_constraint_violation: 5.59563e-06
  feasible: true
  evaluations: 529
  seconds: 0.273503
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -5.59563e-06
  constraint.eigenvalue: -0.416558
  constraint.phase_velocity: -1.74485
  constraint.torque_q31: -0.860109
  constraint.torque_q32: -0.922818
  constraint.torque_q41: -0.991324
  constraint.torque_q42: -0.994154
  constraint.normal_force: -0.279642
  constraint.friction+: -1.84008e-05
  constraint.friction-: -0.568735
  constraint.clearance: -0.106489
  constraint.clearance_mid: -1.34468
  constraint.swing_descent: -3.05767
  constraint.impact_friction+: -0.956256
  constraint.impact_friction-: -0.13898
  constraint.liftoff: -0.213062
