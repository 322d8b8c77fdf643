format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37383508440176394
  theta_minus: 0.39908405576941497
bezier:
  degree: 5
  coefficients:
    q31: [-0.88649981258098354, -1.022488179320441, -0.17686360982437274, 0.081542956085761661, -0.18646389858886508, 0.02089404432583164]
    q32: [0.02089404432583164, -0.15043926510080044, 0.75346397115866059, -0.74539040094912934, -1.3545863375646507, -0.88649981258098354]
    q41: [0.28676490744895627, 0.45933106524995715, 2.2564957714854561e-16, 0, 1.5240833226536077e-16, 0.017815473977683658]
    q42: [0.017815473977683658, 0.21001010247974919, 0, 1.8, 1.3721653220804644, 0.28676490744895627]
properties:
  dtheta_plus: 0.91963504346495817
  step_length: 0.59999999999999998
  step_duration: 1.1939438153185129
  speed: 0.50253621008115501
  max_abs_torque: 54.00542409497519
  min_normal_force_mg: 0.59822384305648024
  max_friction_ratio: 0.60000000121089236
  swing_clearance_mid: 0.11449340537315872
  cost_of_transport: 0.21462256291788712
  torque_cost: 1082.6415783487873
  zero_dynamics_eigenvalue: 0.47601020785117948
  impact_friction_ratio: 0.43798936655189846
  liftoff_velocity: 0.45369668377335604
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.21 m) (step 0.6 m, degree 5, started from the neighbouring load's rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1082.64
  max_constraint_violation: 2.28924e-06
  feasible: true
  evaluations: 461
  seconds: 0.240826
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
  constraint.periodicity: -2.28924e-06
  constraint.eigenvalue: -0.42399
  constraint.phase_velocity: -2.10792
  constraint.torque_q31: -0.888325
  constraint.torque_q32: -0.870373
  constraint.torque_q41: -0.988161
  constraint.torque_q42: -0.993954
  constraint.normal_force: -0.398223
  constraint.friction+: 3.82916e-07
  constraint.friction-: -0.545852
  constraint.clearance: -0.126021
  constraint.clearance_mid: -1.28987
  constraint.swing_descent: -3.29886
  constraint.impact_friction+: -0.950791
  constraint.impact_friction-: -0.148401
  constraint.liftoff: -0.252767
