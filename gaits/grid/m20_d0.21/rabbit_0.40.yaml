format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23983810463849764
  theta_minus: 0.26741586439292564
bezier:
  degree: 5
  coefficients:
    q31: [-0.44073338758387842, -0.23696043827966226, -0.048283684520986359, 0.049033884112848279, 0.0094867359268123262, 0.16818165809447067]
    q32: [0.16818165809447067, 0.21441580726790077, 0.36634733422326549, -0.80116523106143067, -0.8735446661431403, -0.44073338758387842]
    q41: [0.24195035607395357, 0.060867863873758615, 9.3856566071899724e-17, 0, 3.1959186371635222e-16, 0.038628202780101976]
    q42: [0.038628202780101976, 0.14165793038261304, 0.21986671199765423, 1.8, 1.1986124004247043, 0.24195035607395357]
properties:
  dtheta_plus: 0.90819342104374157
  step_length: 0.39999999999999991
  step_duration: 0.9633455308949157
  speed: 0.41521965605467992
  max_abs_torque: 22.068276297456592
  min_normal_force_mg: 1.0847709080731034
  max_friction_ratio: 0.35378377984576503
  swing_clearance_mid: 0.089460860670778186
  cost_of_transport: 0.16932967166016438
  torque_cost: 248.29802625671982
  zero_dynamics_eigenvalue: 0.68305453382808612
  impact_friction_ratio: 0.33172122764011724
  liftoff_velocity: 0.4168675806672103
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.21 m) (step 0.4 m, degree 5, started from the neighbouring load's rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 248.297
  max_constraint_violation: 2.89722e-06
  feasible: true
  evaluations: 534
  seconds: 0.218201
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.89722e-06
  constraint.eigenvalue: -0.216945
  constraint.phase_velocity: -1.61056
  constraint.torque_q31: -0.978355
  constraint.torque_q32: -0.980932
  constraint.torque_q41: -0.994314
  constraint.torque_q42: -0.98819
  constraint.normal_force: -0.884769
  constraint.friction+: -0.267087
  constraint.friction-: -0.552166
  constraint.clearance: -3.74737e-07
  constraint.clearance_mid: -0.789217
  constraint.swing_descent: -3.29354
  constraint.impact_friction+: -0.884335
  constraint.impact_friction-: -0.254634
  constraint.liftoff: -0.321578
