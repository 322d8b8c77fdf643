format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.39148129724273867
  theta_minus: 0.38195020632218896
bezier:
  degree: 5
  coefficients:
    q31: [-0.77107157297447326, -0.66760961612519254, -0.16795573927530025, -0.31771263564229624, -0.55849447616932191, -0.037895416467002285]
    q32: [-0.037895416467002285, 0.39182229914296879, 0.85763796529702474, -1.4655788075285039, -1.2585632890678453, -0.77107157297447326]
    q41: [0.17465452011660942, 0.36871640031841391, 0, 0, 0.68135536162047039, 0.2483866054866414]
    q42: [0.2483866054866414, -0.2340824001957508, 7.5726757187784179e-17, 1.6735085136705636, 0.8649962546047667, 0.17465452011660942]
properties:
  dtheta_plus: 1.6685047996954325
  step_length: 0.49499999999999988
  step_duration: 0.8067558240954873
  speed: 0.61356854851959752
  max_abs_torque: 44.374058751727496
  min_normal_force_mg: 0.83939198388100722
  max_friction_ratio: 0.39144228007907678
  swing_clearance_mid: 0.051789928057646539
  cost_of_transport: 0.19174099607591735
  torque_cost: 510.3189624250042
  zero_dynamics_eigenvalue: 0.65699443716093608
  impact_friction_ratio: 0.39423793821019504
  liftoff_velocity: 0.46125446139963189
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.17 m) (step 0.495 m, degree 5, started from the neighbouring load's rabbit_0.49.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 510.316
  max_constraint_violation: 3.83164e-06
  feasible: true
  evaluations: 512
  seconds: 0.168954
  nlopt_status: 3
  settings.step_length: 0.495
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.041
  settings.clearance_floor: 0.049
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.83164e-06
  constraint.eigenvalue: -0.243006
  constraint.phase_velocity: -7.00485
  constraint.torque_q31: -0.912485
  constraint.torque_q32: -0.984665
  constraint.torque_q41: -0.978603
  constraint.torque_q42: -0.995325
  constraint.normal_force: -0.63939
  constraint.friction+: -0.175062
  constraint.friction-: -0.277082
  constraint.clearance: 4.00486e-07
  constraint.clearance_mid: -0.263169
  constraint.swing_descent: -1.75833
  constraint.impact_friction+: -0.924953
  constraint.impact_friction-: -0.191423
  constraint.liftoff: -0.183117
