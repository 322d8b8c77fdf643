format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17297928857454628
  theta_minus: 0.20659140168373552
bezier:
  degree: 5
  coefficients:
    q31: [-0.31849364207756586, -0.07909015953883794, -0.0057100088415170704, 0.04194477602152178, 0.074175901074962691, 0.12084533058042696]
    q32: [0.12084533058042696, 0.10309134263670978, -0.36590207401896818, -0.81329951060349459, -0.70395670453304771, -0.31849364207756586]
    q41: [0.27495102806466537, -0.0054133323476304729, 1.0041430192287337e-16, 1.4291342411892068e-16, 5.4955764816173048e-16, 0.1554144632652433]
    q42: [0.1554144632652433, 0.36337615653534827, 1.7999999999999998, 1.8, 1.1993078618058253, 0.27495102806466537]
properties:
  dtheta_plus: 0.80504757095613144
  step_length: 0.30000000000000004
  step_duration: 0.75329790269147967
  speed: 0.39824881886451752
  max_abs_torque: 17.730248520292125
  min_normal_force_mg: 0.75089544544204978
  max_friction_ratio: 0.30882181475012616
  swing_clearance_mid: 0.19961364834302647
  cost_of_transport: 0.17346418122209434
  torque_cost: 117.81500933149353
  zero_dynamics_eigenvalue: 0.7050461120038416
  impact_friction_ratio: 0.2929170338321771
  liftoff_velocity: 0.44654257013547249
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.21 m) (step 0.3 m, degree 5, started from the neighbouring load's rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 117.815
  max_constraint_violation: 3.48681e-07
  feasible: true
  evaluations: 555
  seconds: 0.281369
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
  constraint.periodicity: 9.01314e-08
  constraint.eigenvalue: -0.194954
  constraint.phase_velocity: -2.14994
  constraint.torque_q31: -0.99431
  constraint.torque_q32: -0.997533
  constraint.torque_q41: -0.99828
  constraint.torque_q42: -0.986028
  constraint.normal_force: -0.550896
  constraint.friction+: -0.262413
  constraint.friction-: -0.401282
  constraint.clearance: 3.48681e-07
  constraint.clearance_mid: -2.99227
  constraint.swing_descent: -5.58427
  constraint.impact_friction+: -0.856912
  constraint.impact_friction-: -0.2947
  constraint.liftoff: -0.425673
