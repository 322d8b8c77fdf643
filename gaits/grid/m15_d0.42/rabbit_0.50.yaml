format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30566923845003702
  theta_minus: 0.33296844533542713
bezier:
  degree: 5
  coefficients:
    q31: [-0.57845376788886627, -0.48697987238071461, -0.050766736654095659, 0.013272254909761718, -0.010319915621366402, 0.17954438226483199]
    q32: [0.17954438226483199, 0.17138923812782494, 0.66151576116739785, -0.88438184029371181, -1.0143713173661963, -0.57845376788886627]
    q41: [0.27014386547514413, 0.27193092465783958, 1.3426460860248784e-16, 1.9582515002902767e-17, 1.1102375830039375e-16, 0.031422932738675906]
    q42: [0.031422932738675906, 0.19513118206895008, 9.6997589179938303e-18, 1.8, 1.2048675489342957, 0.27014386547514413]
properties:
  dtheta_plus: 0.90962163696978326
  step_length: 0.5
  step_duration: 1.1151293820154724
  speed: 0.44837846447584906
  max_abs_torque: 36.960796341357764
  min_normal_force_mg: 0.58544436180294457
  max_friction_ratio: 0.59610405352487339
  swing_clearance_mid: 0.088324988628548762
  cost_of_transport: 0.18829303763735306
  torque_cost: 599.74521585450771
  zero_dynamics_eigenvalue: 0.57326087973634055
  impact_friction_ratio: 0.37804985605736047
  liftoff_velocity: 0.42632217882707513
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.42 m) (step 0.5 m, degree 5, started from the neighbouring load's rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 599.741
  max_constraint_violation: 5.15032e-06
  feasible: true
  evaluations: 533
  seconds: 0.240836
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
  constraint.periodicity: -5.15032e-06
  constraint.eigenvalue: -0.326739
  constraint.phase_velocity: -1.51534
  constraint.torque_q31: -0.939284
  constraint.torque_q32: -0.953257
  constraint.torque_q41: -0.981206
  constraint.torque_q42: -0.990006
  constraint.normal_force: -0.38544
  constraint.friction+: -0.00227857
  constraint.friction-: -0.576319
  constraint.clearance: -0.0656759
  constraint.clearance_mid: -0.7665
  constraint.swing_descent: -3.34702
  constraint.impact_friction+: -0.914856
  constraint.impact_friction-: -0.207609
  constraint.liftoff: -0.259474
