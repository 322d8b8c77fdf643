format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.20468387175324387
  theta_minus: 0.23479584854004079
bezier:
  degree: 5
  coefficients:
    q31: [-0.37025779780974299, -0.1239381986389112, 0.0017442104318263921, 0.0075915542504276538, 0.073650509780594814, 0.16745163954958328]
    q32: [0.16745163954958328, 0.17143799422446371, -0.16128396856059241, -0.94878159004367679, -0.86964638841709729, -0.37025779780974299]
    q41: [0.24033649555965664, -0.017808471943749515, 4.695760061171007e-17, 0.016286303344782767, 5.8062807186866346e-16, 0.060343323290427874]
    q42: [0.060343323290427874, 0.21622033937336482, 1.6297212761186697, 1.8, 1.4039542902417859, 0.24033649555965664]
properties:
  dtheta_plus: 0.99622908135875565
  step_length: 0.28666666666666674
  step_duration: 0.71251851864583426
  speed: 0.40232872432773609
  max_abs_torque: 12.347918734590625
  min_normal_force_mg: 0.76364426080426262
  max_friction_ratio: 0.30123337366554825
  swing_clearance_mid: 0.16275308065484179
  cost_of_transport: 0.12600947735834922
  torque_cost: 65.713343987787411
  zero_dynamics_eigenvalue: 0.70413753842829208
  impact_friction_ratio: 0.24453657187024438
  liftoff_velocity: 0.38653651417456092
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0 m) (step 0.286667 m, degree 5, started from the neighbouring load's rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 65.7115
  max_constraint_violation: 9.94342e-06
  feasible: true
  evaluations: 608
  seconds: 0.453585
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
  constraint.periodicity: -9.94342e-06
  constraint.eigenvalue: -0.195862
  constraint.phase_velocity: -3.39858
  constraint.torque_q31: -0.995984
  constraint.torque_q32: -0.997766
  constraint.torque_q41: -0.998876
  constraint.torque_q42: -0.993223
  constraint.normal_force: -0.563632
  constraint.friction+: -0.292318
  constraint.friction-: -0.365872
  constraint.clearance: 5.59479e-07
  constraint.clearance_mid: -2.96959
  constraint.swing_descent: -3.92145
  constraint.impact_friction+: -0.820365
  constraint.impact_friction-: -0.345289
  constraint.liftoff: -0.295239
