format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20406787715585548
  theta_minus: 0.23903280036806138
bezier:
  degree: 5
  coefficients:
    q31: [-0.38823181442635518, -0.14460876720391, -0.057444893161358063, 0.06489705141894557, 0.058854084754901656, 0.14733606547450509]
    q32: [0.14733606547450509, 0.18122454132466834, -0.21648514884995376, -0.7866951822392434, -0.81248614375011929, -0.38823181442635518]
    q41: [0.26230115733764642, -0.012032673955218953, 3.5751767451794089e-19, 3.2584276784523532e-17, 2.6858939085159263e-18, 0.077366752583759565]
    q42: [0.077366752583759565, 0.19095653362655918, 1.5402783512616685, 1.7999999999999998, 1.3303821618419085, 0.26230115733764642]
properties:
  dtheta_plus: 0.89277161432246599
  step_length: 0.34999999999999992
  step_duration: 0.80554439338228367
  speed: 0.43448877911052874
  max_abs_torque: 17.620316471642667
  min_normal_force_mg: 0.87395487270579642
  max_friction_ratio: 0.29214993572944797
  swing_clearance_mid: 0.18227425586463042
  cost_of_transport: 0.16425889164583973
  torque_cost: 132.10168215529239
  zero_dynamics_eigenvalue: 0.7117124674857801
  impact_friction_ratio: 0.31836965552669105
  liftoff_velocity: 0.44116268775291367
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0 m) (step 0.35 m, degree 5, started from the neighbouring load's rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 132.101
  max_constraint_violation: 1.36902e-06
  feasible: true
  evaluations: 522
  seconds: 0.224435
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -1.36902e-06
  constraint.eigenvalue: -0.188288
  constraint.phase_velocity: -2.61145
  constraint.torque_q31: -0.991247
  constraint.torque_q32: -0.995313
  constraint.torque_q41: -0.998886
  constraint.torque_q42: -0.986201
  constraint.normal_force: -0.673953
  constraint.friction+: -0.384084
  constraint.friction-: -0.416487
  constraint.clearance: 2.03926e-08
  constraint.clearance_mid: -2.64549
  constraint.swing_descent: -4.50736
  constraint.impact_friction+: -0.875091
  constraint.impact_friction-: -0.268358
  constraint.liftoff: -0.403897
