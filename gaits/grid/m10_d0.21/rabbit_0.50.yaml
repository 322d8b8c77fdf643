format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30442631474845616
  theta_minus: 0.3345099144303213
bezier:
  degree: 5
  coefficients:
    q31: [-0.66306056851638118, -0.58136441148225049, -0.22238144166689663, 0.11652440392862433, -0.067448951286439712, 0.101294955927103]
    q32: [0.101294955927103, 0.080391400451831893, 0.3965028205282623, -0.73291136291827219, -1.0814365166115136, -0.66306056851638118]
    q41: [0.28358639088954485, 0.25706795460097165, 1.3202342559850196e-16, 0, 0, 0.032747800360131411]
    q42: [0.032747800360131411, 0.16813073897274353, 4.730064911528508e-17, 1.8, 1.2503160703481455, 0.28358639088954485]
properties:
  dtheta_plus: 0.96182334468731112
  step_length: 0.5
  step_duration: 1.0305345796254908
  speed: 0.48518507761448071
  max_abs_torque: 33.291631024202147
  min_normal_force_mg: 0.678557319123963
  max_friction_ratio: 0.53579080702159543
  swing_clearance_mid: 0.086667198636741938
  cost_of_transport: 0.1625617309825754
  torque_cost: 420.49098016262661
  zero_dynamics_eigenvalue: 0.57070776491724451
  impact_friction_ratio: 0.39067077426762836
  liftoff_velocity: 0.45518792057175583
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 10 kg at 0.21 m) (step 0.5 m, degree 5, started from the neighbouring load's rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 420.489
  max_constraint_violation: 3.40418e-06
  feasible: true
  evaluations: 517
  seconds: 0.320104
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -3.40418e-06
  constraint.eigenvalue: -0.329292
  constraint.phase_velocity: -2.61485
  constraint.torque_q31: -0.95074
  constraint.torque_q32: -0.953115
  constraint.torque_q41: -0.985841
  constraint.torque_q42: -0.992288
  constraint.normal_force: -0.478555
  constraint.friction+: -0.0435686
  constraint.friction-: -0.472007
  constraint.clearance: -0.0602505
  constraint.clearance_mid: -0.733344
  constraint.swing_descent: -3.44938
  constraint.impact_friction+: -0.922753
  constraint.impact_friction-: -0.194978
  constraint.liftoff: -0.297467
