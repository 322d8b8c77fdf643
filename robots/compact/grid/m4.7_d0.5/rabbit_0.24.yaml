format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.17285365737345204
  theta_minus: 0.20243020722240443
bezier:
  degree: 5
  coefficients:
    q31: [-0.31535358558385179, -0.069480487551892123, 0.024625127419356956, 0.004050424744645874, 0.083431319564016823, 0.12308237623773176]
    q32: [0.12308237623773176, 0.063897826010405612, -0.33297596241315353, -0.96819178718566035, -0.77520400665843647, -0.31535358558385179]
    q41: [0.25299398870403517, -0.024947586304044922, 1.666414342677158e-15, 1.7237537399602374e-15, 3.5779892870650072e-15, 0.13730951355460347]
    q42: [0.13730951355460347, 0.39209914757111891, 1.8, 1.7999999999999992, 1.3082967024217096, 0.25299398870403517]
properties:
  dtheta_plus: 0.90478998555286905
  step_length: 0.24500000000000008
  step_duration: 0.65004070055828256
  speed: 0.37689947689365244
  max_abs_torque: 13.861000234902264
  min_normal_force_mg: 0.66313902723962526
  max_friction_ratio: 0.30029894792026224
  swing_clearance_mid: 0.17117966629968495
  cost_of_transport: 0.1481882631802707
  torque_cost: 63.642821165535302
  zero_dynamics_eigenvalue: 0.70921737280911756
  impact_friction_ratio: 0.21301606195638903
  liftoff_velocity: 0.40279594193195345
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.5 m) (step 0.245 m, degree 5, started from the neighbouring load's rabbit_0.24.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 63.6421
  max_constraint_violation: 5.42552e-06
  feasible: true
  evaluations: 506
  seconds: 0.160432
  nlopt_status: 3
  settings.step_length: 0.245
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
  constraint.periodicity: -5.42552e-06
  constraint.eigenvalue: -0.190783
  constraint.phase_velocity: -3.00013
  constraint.torque_q31: -0.997998
  constraint.torque_q32: -0.998166
  constraint.torque_q41: -0.999234
  constraint.torque_q42: -0.991461
  constraint.normal_force: -0.463132
  constraint.friction+: -0.235821
  constraint.friction-: -0.356221
  constraint.clearance: -4.22536e-07
  constraint.clearance_mid: -3.17511
  constraint.swing_descent: -5.22312
  constraint.impact_friction+: -0.795175
  constraint.impact_friction-: -0.378492
  constraint.liftoff: -0.315701
