format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23625079660591677
  theta_minus: 0.27155737803985308
bezier:
  degree: 5
  coefficients:
    q31: [-0.4679440906143561, -0.29367208471051187, -0.14649128325499669, 0.092986615965942696, 0.033270032787120971, 0.15230787249552957]
    q32: [0.15230787249552957, 0.1817484571940329, 0.13540460527971837, -0.72055403302837906, -0.81268387044402191, -0.4679440906143561]
    q41: [0.2748961648607457, 0.12371049830993924, 7.7610934928545839e-17, 1.3400259050313066e-16, 7.4242290806004392e-16, 0.050008587932514018]
    q42: [0.050008587932514018, 0.15628580081340004, 0.43757878263374034, 1.8, 1.1303358535843524, 0.2748961648607457]
properties:
  dtheta_plus: 0.93476318953330495
  step_length: 0.40000000000000002
  step_duration: 0.86655502348499269
  speed: 0.46159792414719913
  max_abs_torque: 18.937827443239378
  min_normal_force_mg: 0.81413951799130035
  max_friction_ratio: 0.36985212408357998
  swing_clearance_mid: 0.10085326880957407
  cost_of_transport: 0.1296550186188074
  torque_cost: 167.08361883546405
  zero_dynamics_eigenvalue: 0.66837381412479813
  impact_friction_ratio: 0.38665428682530845
  liftoff_velocity: 0.42568560452846715
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.21 m) (step 0.4 m, degree 5, started from the neighbouring load's rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 167.083
  max_constraint_violation: 2.74301e-06
  feasible: true
  evaluations: 636
  seconds: 0.318423
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.74301e-06
  constraint.eigenvalue: -0.231626
  constraint.phase_velocity: -2.91463
  constraint.torque_q31: -0.98406
  constraint.torque_q32: -0.988217
  constraint.torque_q41: -0.994727
  constraint.torque_q42: -0.995709
  constraint.normal_force: -0.614138
  constraint.friction+: -0.187372
  constraint.friction-: -0.394669
  constraint.clearance: -4.22005e-07
  constraint.clearance_mid: -1.01707
  constraint.swing_descent: -3.38937
  constraint.impact_friction+: -0.920259
  constraint.impact_friction-: -0.198989
  constraint.liftoff: -0.337415
