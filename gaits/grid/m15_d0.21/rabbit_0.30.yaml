format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17387393395845427
  theta_minus: 0.20558891903761967
bezier:
  degree: 5
  coefficients:
    q31: [-0.31849150197961967, -0.071033636294383279, 0.0064477216498192791, 0.025934196217673684, 0.063351662694923705, 0.11869851274545408]
    q32: [0.11869851274545408, 0.10366846415461493, -0.34222530540342333, -0.83633381353238923, -0.73039228772721099, -0.31849150197961967]
    q41: [0.2679218275880742, -0.022476131945915301, 3.1058450771876336e-20, 3.0312427484472759e-17, 4.9608175930422749e-16, 0.15246750413007462]
    q42: [0.15246750413007462, 0.36125070814192439, 1.7999999999999998, 1.8, 1.2375396136454069, 0.2679218275880742]
properties:
  dtheta_plus: 0.79841272707923949
  step_length: 0.29999999999999993
  step_duration: 0.77279435566597077
  speed: 0.38820159308936597
  max_abs_torque: 20.942236816333171
  min_normal_force_mg: 0.82149712196792257
  max_friction_ratio: 0.29830379279536828
  swing_clearance_mid: 0.20109867796519038
  cost_of_transport: 0.19268001377938276
  torque_cost: 136.08713630911762
  zero_dynamics_eigenvalue: 0.71136834216330824
  impact_friction_ratio: 0.27799360262898865
  liftoff_velocity: 0.44368687946771124
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.21 m) (step 0.3 m, degree 5, started from the neighbouring load's rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 136.087
  max_constraint_violation: 3.66419e-07
  feasible: true
  evaluations: 637
  seconds: 0.330234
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
  constraint.periodicity: 3.09071e-07
  constraint.eigenvalue: -0.188632
  constraint.phase_velocity: -1.88623
  constraint.torque_q31: -0.994373
  constraint.torque_q32: -0.99703
  constraint.torque_q41: -0.998657
  constraint.torque_q42: -0.980508
  constraint.normal_force: -0.621498
  constraint.friction+: -0.302023
  constraint.friction-: -0.43498
  constraint.clearance: 3.66419e-07
  constraint.clearance_mid: -3.02197
  constraint.swing_descent: -5.62611
  constraint.impact_friction+: -0.845915
  constraint.impact_friction-: -0.310242
  constraint.liftoff: -0.420368
