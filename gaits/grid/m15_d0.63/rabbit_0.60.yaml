format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37370489384837136
  theta_minus: 0.39927055018898738
bezier:
  degree: 5
  coefficients:
    q31: [-0.70217739895862241, -0.80830644224886106, 0.0022418636508515491, -0.099041148493566267, -0.0086584485413963401, 0.20549547231530882]
    q32: [0.20549547231530882, 0.12683238295918597, 1.1033012752543274, -1.0621874770075244, -1.1332115982623969, -0.70217739895862241]
    q41: [0.28864806746851296, 0.6177162457541534, 0, 0, 0, 0.019253212995368089]
    q42: [0.019253212995368089, 0.26410623966232011, 4.8013656303993129e-16, 1.8, 1.2637960460822435, 0.28864806746851296]
properties:
  dtheta_plus: 0.83629815302374066
  step_length: 0.60000000000000009
  step_duration: 1.2200099099660549
  speed: 0.49179928384081262
  max_abs_torque: 61.13217825935989
  min_normal_force_mg: 0.48256708478478239
  max_friction_ratio: 0.59994240772347529
  swing_clearance_mid: 0.11573414705048285
  cost_of_transport: 0.23168183735627887
  torque_cost: 1469.8368410209482
  zero_dynamics_eigenvalue: 0.48454419926764153
  impact_friction_ratio: 0.44115450314271348
  liftoff_velocity: 0.38650500639428931
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.63 m) (step 0.6 m, degree 5, started from the neighbouring load's rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:57:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1469.83
  max_constraint_violation: 7.37582e-06
  feasible: true
  evaluations: 478
  seconds: 0.232178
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
  constraint.periodicity: -7.37582e-06
  constraint.eigenvalue: -0.415456
  constraint.phase_velocity: -1.66212
  constraint.torque_q31: -0.835016
  constraint.torque_q32: -0.955501
  constraint.torque_q41: -0.991535
  constraint.torque_q42: -0.993751
  constraint.normal_force: -0.282562
  constraint.friction+: -2.61427e-05
  constraint.friction-: -0.579048
  constraint.clearance: -0.112745
  constraint.clearance_mid: -1.31468
  constraint.swing_descent: -3.14216
  constraint.impact_friction+: -0.952579
  constraint.impact_friction-: -0.145332
  constraint.liftoff: -0.19964
