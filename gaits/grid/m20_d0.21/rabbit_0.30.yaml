format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17458909137927819
  theta_minus: 0.20478172495971425
bezier:
  degree: 5
  coefficients:
    q31: [-0.31799147090172786, -0.064089423115114286, 0.019636322266932439, 0.012389944348323696, 0.054401957081136168, 0.11750001279528692]
    q32: [0.11750001279528692, 0.10437989901938523, -0.31704748902715041, -0.85588038734352689, -0.75355207548860159, -0.31799147090172786]
    q41: [0.26193571252398495, -0.036577144713121734, 1.2346216713907122e-18, 1.4826193658196155e-18, 4.5300270696060915e-18, 0.14969437780794032]
    q42: [0.14969437780794032, 0.35968389809738471, 1.8, 1.8, 1.2727243670475383, 0.26193571252398495]
properties:
  dtheta_plus: 0.79175178528564572
  step_length: 0.29999999999999993
  step_duration: 0.79252912208626514
  speed: 0.37853498583153083
  max_abs_torque: 24.024306468108062
  min_normal_force_mg: 0.89938474127190615
  max_friction_ratio: 0.28978502835757958
  swing_clearance_mid: 0.20258507692931105
  cost_of_transport: 0.21224568899343885
  torque_cost: 156.59888466445221
  zero_dynamics_eigenvalue: 0.71610630838318423
  impact_friction_ratio: 0.26632386381389678
  liftoff_velocity: 0.44032535088692804
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0.21 m) (step 0.3 m, degree 5, started from the neighbouring load's rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 156.599
  max_constraint_violation: 3.55938e-07
  feasible: true
  evaluations: 588
  seconds: 0.296936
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
  constraint.periodicity: 3.11167e-07
  constraint.eigenvalue: -0.183894
  constraint.phase_velocity: -1.64433
  constraint.torque_q31: -0.994466
  constraint.torque_q32: -0.996492
  constraint.torque_q41: -0.998832
  constraint.torque_q42: -0.974348
  constraint.normal_force: -0.699385
  constraint.friction+: -0.340832
  constraint.friction-: -0.47138
  constraint.clearance: 3.55938e-07
  constraint.clearance_mid: -3.0517
  constraint.swing_descent: -5.65817
  constraint.impact_friction+: -0.837144
  constraint.impact_friction-: -0.322437
  constraint.liftoff: -0.414351
