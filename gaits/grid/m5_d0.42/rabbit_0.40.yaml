format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2360421881586959
  theta_minus: 0.2718036627577502
bezier:
  degree: 5
  coefficients:
    q31: [-0.45006628048214153, -0.27162125145118143, -0.10686700115700547, 0.064057733693062155, 0.047447898967101505, 0.17051496665071431]
    q32: [0.17051496665071431, 0.20353813049953134, 0.19303691301117001, -0.7632442133729358, -0.79654913490907531, -0.45006628048214153]
    q41: [0.27685996764297932, 0.13026741178898099, 1.0487647242539685e-16, 2.4403106395925408e-17, 1.2701026456176853e-17, 0.051389175210159822]
    q42: [0.051389175210159822, 0.16402669164316452, 0.40208227435608129, 1.8, 1.1167416282920646, 0.27685996764297932]
properties:
  dtheta_plus: 0.93407208908768058
  step_length: 0.39999999999999997
  step_duration: 0.87580848285503032
  speed: 0.45672085602099682
  max_abs_torque: 19.341014991301318
  min_normal_force_mg: 0.78442960048283072
  max_friction_ratio: 0.37809074492365952
  swing_clearance_mid: 0.098042208439303224
  cost_of_transport: 0.1335936294030213
  torque_cost: 176.2241434190131
  zero_dynamics_eigenvalue: 0.666994984224071
  impact_friction_ratio: 0.38306077282614243
  liftoff_velocity: 0.42501941276404376
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.42 m) (step 0.4 m, degree 5, started from the neighbouring load's rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 176.223
  max_constraint_violation: 3.45791e-06
  feasible: true
  evaluations: 616
  seconds: 0.291549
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
  constraint.periodicity: -3.45791e-06
  constraint.eigenvalue: -0.233005
  constraint.phase_velocity: -2.71183
  constraint.torque_q31: -0.983374
  constraint.torque_q32: -0.989029
  constraint.torque_q41: -0.994679
  constraint.torque_q42: -0.995421
  constraint.normal_force: -0.584428
  constraint.friction+: -0.174071
  constraint.friction-: -0.40249
  constraint.clearance: -4.40165e-07
  constraint.clearance_mid: -0.960844
  constraint.swing_descent: -3.43365
  constraint.impact_friction+: -0.918013
  constraint.impact_friction-: -0.202585
  constraint.liftoff: -0.328817
