format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.27673715428517737
  theta_minus: 0.2929161167969363
bezier:
  degree: 5
  coefficients:
    q31: [-0.52239274273686476, -0.40013810422753238, -0.061846215872849379, -0.023437297235127368, -0.01452432143867778, 0.13828430084890411]
    q32: [0.13828430084890411, 0.12473451408813768, 0.59337535185640078, -0.78904730131244039, -0.9510556702824644, -0.52239274273686476]
    q41: [0.1977553497579507, 0.17571988079333903, 5.3361094353502151e-20, 5.3409648579483495e-22, 0.0032529062345575499, 0.030931698255350595]
    q42: [0.030931698255350595, 0.2222863641159068, 0, 1.3342938834120115, 1.0886600373942783, 0.1977553497579507]
properties:
  dtheta_plus: 1.038858347900264
  step_length: 0.37
  step_duration: 0.91786555604045017
  speed: 0.40310914552249977
  max_abs_torque: 18.606986752761092
  min_normal_force_mg: 0.71348846429607571
  max_friction_ratio: 0.43560133955523628
  swing_clearance_mid: 0.049105381394673131
  cost_of_transport: 0.099111838284944256
  torque_cost: 167.78692561254763
  zero_dynamics_eigenvalue: 0.63543294663552319
  impact_friction_ratio: 0.2992796096226209
  liftoff_velocity: 0.36537296646289164
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.17 m) (step 0.37 m, degree 5, started from the neighbouring load's rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 167.785
  max_constraint_violation: 3.66834e-06
  feasible: true
  evaluations: 533
  seconds: 0.166838
  nlopt_status: 3
  settings.step_length: 0.37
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
  constraint.periodicity: -3.66834e-06
  constraint.eigenvalue: -0.264567
  constraint.phase_velocity: -2.26238
  constraint.torque_q31: -0.984612
  constraint.torque_q32: -0.988754
  constraint.torque_q41: -0.994367
  constraint.torque_q42: -0.998577
  constraint.normal_force: -0.513486
  constraint.friction+: -0.117295
  constraint.friction-: -0.453641
  constraint.clearance: 8.6877e-07
  constraint.clearance_mid: -0.197692
  constraint.swing_descent: -2.15695
  constraint.impact_friction+: -0.861524
  constraint.impact_friction-: -0.288095
  constraint.liftoff: -0.234043
