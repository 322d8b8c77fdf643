format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.339681328294684
  theta_minus: 0.36562321947243459
bezier:
  degree: 5
  coefficients:
    q31: [-0.75635021324883578, -0.76140362743290091, -0.1760844570514733, 0.10895346643515444, -0.1232689379518789, 0.075185397086963812]
    q32: [0.075185397086963812, -0.0084841489414535926, 0.6069885763082713, -0.74976804403404784, -1.2222811136301726, -0.75635021324883578]
    q41: [0.27702368636231711, 0.33207604403295971, 1.0736777881158698e-17, 1.1114342817397302e-17, 0, 0.024561561224955161]
    q42: [0.024561561224955161, 0.18905403773147494, 9.6662447028595094e-17, 1.8, 1.317644379379177, 0.27702368636231711]
properties:
  dtheta_plus: 0.93613750846665245
  step_length: 0.55000000000000004
  step_duration: 1.1433460381059368
  speed: 0.48104421729674085
  max_abs_torque: 43.944837877192057
  min_normal_force_mg: 0.64363170303903261
  max_friction_ratio: 0.59997587516291173
  swing_clearance_mid: 0.098538537665244397
  cost_of_transport: 0.19213385853095805
  torque_cost: 737.75736626864511
  zero_dynamics_eigenvalue: 0.52549285299746684
  impact_friction_ratio: 0.40409110518701757
  liftoff_velocity: 0.45550339754818425
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.21 m) (step 0.55 m, degree 5, started from the neighbouring load's rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 737.753
  max_constraint_violation: 3.74806e-06
  feasible: true
  evaluations: 444
  seconds: 0.221508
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
  constraint.periodicity: -3.74806e-06
  constraint.eigenvalue: -0.374507
  constraint.phase_velocity: -1.99878
  constraint.torque_q31: -0.930155
  constraint.torque_q32: -0.91417
  constraint.torque_q41: -0.982508
  constraint.torque_q42: -0.990973
  constraint.normal_force: -0.443629
  constraint.friction+: -1.44938e-05
  constraint.friction-: -0.543432
  constraint.clearance: -0.103939
  constraint.clearance_mid: -0.970771
  constraint.swing_descent: -3.38776
  constraint.impact_friction+: -0.930956
  constraint.impact_friction-: -0.181639
  constraint.liftoff: -0.271983
