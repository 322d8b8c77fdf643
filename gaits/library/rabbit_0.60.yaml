format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36965425521125755
  theta_minus: 0.40482685017313519
bezier:
  degree: 5
  coefficients:
    q31: [-1.0819092929992413, -1.3003147587774184, -0.74890458628515799, 0.22977627615165108, -0.26357926748096067, -0.14254788661683837]
    q32: [-0.14254788661683837, -0.29895579668041128, -0.37249347866512689, -0.1378093704683104, -1.3231305229019401, -1.0819092929992413]
    q41: [0.33806908061765395, 0.62269433609039804, 9.442213220960886e-05, 6.7762635780344027e-21, 0.0095599775776684329, 0.0083084786216334836]
    q42: [0.0083084786216334836, 0.12784408381728449, 0.94703211287287636, 1.2048066290395456, 1.226257028012234, 0.33806908061765395]
properties:
  dtheta_plus: 0.97376783514410359
  step_length: 0.60000000000000009
  step_duration: 1.0524780558710967
  speed: 0.570083144872225
  max_abs_torque: 56.051682803542235
  min_normal_force_mg: 0.38932869848573759
  max_friction_ratio: 0.59999767134742399
  swing_clearance_mid: 0.13544647595728565
  cost_of_transport: 0.15682281538658796
  torque_cost: 631.86076298820626
  zero_dynamics_eigenvalue: 0.46445073198388659
  impact_friction_ratio: 0.52488526848194217
  liftoff_velocity: 0.43243408914280695
provenance:
  command: rcbf gait library --out gaits/library (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: d53ae2a-dirty
  date: 2026-12-13T12:38:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 631.853
  max_constraint_violation: 9.97709e-06
  feasible: true
  evaluations: 2108
  seconds: 0.834737
  nlopt_status: 3
  settings.step_length: 0.6
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.02
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -9.97709e-06
  constraint.eigenvalue: -0.435549
  constraint.phase_velocity: -5.38798
  constraint.torque_q31: -0.9463
  constraint.torque_q32: -0.860361
  constraint.torque_q41: -0.993816
  constraint.torque_q42: -0.997337
  constraint.normal_force: -0.189325
  constraint.friction+: -1.1006e-07
  constraint.friction-: -0.350609
  constraint.clearance: -0.172407
  constraint.clearance_mid: -1.70893
  constraint.swing_descent: -6.30295
  constraint.impact_friction+: -0.996018
  constraint.impact_friction-: -0.0665096
  constraint.liftoff: -0.258981
