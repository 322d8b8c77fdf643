format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.277239899361787
  theta_minus: 0.2923149756523658
bezier:
  degree: 5
  coefficients:
    q31: [-0.46909054332926181, -0.34771833011938635, 0.0035261980257645601, -0.053957228240765667, 0.02954521751459805, 0.1884865820918542]
    q32: [0.1884865820918542, 0.16935673408090665, 0.75094291772699573, -0.87558290771571823, -0.89628298669473083, -0.46909054332926181]
    q41: [0.19082760502577786, 0.19432519000804577, 4.2624970802562027e-16, 1.0433647314661564e-16, 0, 0.029501333444212074]
    q42: [0.029501333444212074, 0.25648956636252729, 1.4099213496085814e-16, 1.3242550677738387, 1.0285571305846848, 0.19082760502577786]
properties:
  dtheta_plus: 1.0159602934952532
  step_length: 0.37
  step_duration: 0.99992796751559465
  speed: 0.37002665393917944
  max_abs_torque: 19.585385331807583
  min_normal_force_mg: 0.68550373077846316
  max_friction_ratio: 0.43988110651465395
  swing_clearance_mid: 0.049245088105154711
  cost_of_transport: 0.10857191232958932
  torque_cost: 215.36887254556706
  zero_dynamics_eigenvalue: 0.63479312070077654
  impact_friction_ratio: 0.29223202245526403
  liftoff_velocity: 0.3527848775751975
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.5 m) (step 0.37 m, degree 5, started from the neighbouring load's rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 215.366
  max_constraint_violation: 5.76118e-06
  feasible: true
  evaluations: 522
  seconds: 0.166705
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
  constraint.periodicity: -5.76118e-06
  constraint.eigenvalue: -0.265207
  constraint.phase_velocity: -1.27261
  constraint.torque_q31: -0.983541
  constraint.torque_q32: -0.982951
  constraint.torque_q41: -0.994272
  constraint.torque_q42: -0.998499
  constraint.normal_force: -0.485499
  constraint.friction+: -0.10976
  constraint.friction-: -0.513401
  constraint.clearance: 8.98003e-07
  constraint.clearance_mid: -0.2011
  constraint.swing_descent: -2.26704
  constraint.impact_friction+: -0.856412
  constraint.impact_friction-: -0.295412
  constraint.liftoff: -0.21286
