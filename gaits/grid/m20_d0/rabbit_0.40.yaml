format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2393591972651184
  theta_minus: 0.26793917212940066
bezier:
  degree: 5
  coefficients:
    q31: [-0.54063416764810945, -0.33469219940706874, -0.1658311746549482, 0.010083082608829792, -0.05161380699574291, 0.072176472984439827]
    q32: [0.072176472984439827, 0.12256216999981048, 0.18911111481635412, -0.84492655495633706, -0.9728036012379474, -0.54063416764810945]
    q41: [0.24559802282752863, 0.045687956829880333, 0, 0.00074016525418108762, 1.6130054032487324e-16, 0.034573480351468129]
    q42: [0.034573480351468129, 0.11149265109703671, 0.33456877021317533, 1.8, 1.3150474002164736, 0.24559802282752863]
properties:
  dtheta_plus: 0.94661626775650665
  step_length: 0.40000000000000002
  step_duration: 0.88261712947947735
  speed: 0.45319763988253847
  max_abs_torque: 20.38914912754224
  min_normal_force_mg: 1.2372629045660191
  max_friction_ratio: 0.32712534028980622
  swing_clearance_mid: 0.097765975244215486
  cost_of_transport: 0.16127853654850749
  torque_cost: 201.70631131055063
  zero_dynamics_eigenvalue: 0.68710714872642376
  impact_friction_ratio: 0.3300931335190439
  liftoff_velocity: 0.43834412232753361
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0 m) (step 0.4 m, degree 5, started from the neighbouring load's rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 201.705
  max_constraint_violation: 1.52331e-06
  feasible: true
  evaluations: 590
  seconds: 0.28688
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
  constraint.periodicity: -1.52331e-06
  constraint.eigenvalue: -0.212893
  constraint.phase_velocity: -2.53583
  constraint.torque_q31: -0.981524
  constraint.torque_q32: -0.986898
  constraint.torque_q41: -0.994688
  constraint.torque_q42: -0.991701
  constraint.normal_force: -1.03726
  constraint.friction+: -0.365763
  constraint.friction-: -0.513557
  constraint.clearance: -0.000802171
  constraint.clearance_mid: -0.95532
  constraint.swing_descent: -3.51994
  constraint.impact_friction+: -0.883219
  constraint.impact_friction-: -0.256304
  constraint.liftoff: -0.369243
