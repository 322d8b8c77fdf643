format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.20397012793221747
  theta_minus: 0.23566011537134868
bezier:
  degree: 5
  coefficients:
    q31: [-0.36894750613734573, -0.13455958466407253, 0.0057157992086317557, 0.013772633681845331, 0.076593127902809685, 0.16786557747311764]
    q32: [0.16786557747311764, 0.15793489745881084, -0.13291412708037251, -0.94436837755406977, -0.83201024042033311, -0.36894750613734573]
    q41: [0.2489858288147484, 0.011606987038828398, 0, 0.0027145228232100453, 0, 0.070921790993933684]
    q42: [0.070921790993933684, 0.25137638260218881, 1.5149028576404091, 1.7999999999999998, 1.3123896612604273, 0.2489858288147484]
properties:
  dtheta_plus: 0.99926615071437908
  step_length: 0.28666666666666668
  step_duration: 0.70393962789800346
  speed: 0.4072318922045442
  max_abs_torque: 11.256113418896572
  min_normal_force_mg: 0.72869552030753515
  max_friction_ratio: 0.3210449357696617
  swing_clearance_mid: 0.15239302035104768
  cost_of_transport: 0.11823859844207416
  torque_cost: 63.89269904371892
  zero_dynamics_eigenvalue: 0.69162244767406844
  impact_friction_ratio: 0.25194033645847846
  liftoff_velocity: 0.38853756196263467
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.17 m) (step 0.286667 m, degree 5, started from the neighbouring load's rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 63.8921
  max_constraint_violation: 3.85976e-06
  feasible: true
  evaluations: 606
  seconds: 0.195065
  nlopt_status: 3
  settings.step_length: 0.286667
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
  constraint.periodicity: -3.85976e-06
  constraint.eigenvalue: -0.208378
  constraint.phase_velocity: -3.48324
  constraint.torque_q31: -0.995889
  constraint.torque_q32: -0.99772
  constraint.torque_q41: -0.998521
  constraint.torque_q42: -0.994369
  constraint.normal_force: -0.528692
  constraint.friction+: -0.227124
  constraint.friction-: -0.349542
  constraint.clearance: -3.78297e-07
  constraint.clearance_mid: -2.7169
  constraint.swing_descent: -3.91859
  constraint.impact_friction+: -0.826125
  constraint.impact_friction-: -0.337513
  constraint.liftoff: -0.284374
