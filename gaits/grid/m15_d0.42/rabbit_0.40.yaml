format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.41999999999999998
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2384753102048546
  theta_minus: 0.26899808496478045
bezier:
  degree: 5
  coefficients:
    q31: [-0.42346406634316464, -0.22607684091103963, -0.018860275136062574, 0.0031356442000380329, 0.041154263056852117, 0.18931062277591351]
    q32: [0.18931062277591351, 0.23193675867648716, 0.41843124035939377, -0.87357798310042456, -0.82250921811170641, -0.42346406634316464]
    q41: [0.2552297406374483, 0.095792723890173737, 8.9021680448769271e-17, 1.8166082685702484e-16, 5.0683741058266119e-16, 0.044627152738562027]
    q42: [0.044627152738562027, 0.16506799327406813, 0.16782821611722051, 1.8, 1.1367770501391763, 0.2552297406374483]
properties:
  dtheta_plus: 0.91323436389435153
  step_length: 0.39999999999999997
  step_duration: 0.96459555352341897
  speed: 0.41468157150310619
  max_abs_torque: 22.033863566751695
  min_normal_force_mg: 0.90953677508290998
  max_friction_ratio: 0.37546976169672736
  swing_clearance_mid: 0.084449498921747468
  cost_of_transport: 0.16844324368255037
  torque_cost: 259.46549131441105
  zero_dynamics_eigenvalue: 0.67229594698033524
  impact_friction_ratio: 0.33872017602973215
  liftoff_velocity: 0.41723373270035313
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.42 m) (step 0.4 m, degree 5, started from the neighbouring load's rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 259.463
  max_constraint_violation: 4.59359e-06
  feasible: true
  evaluations: 570
  seconds: 0.261175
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
  constraint.periodicity: -4.59359e-06
  constraint.eigenvalue: -0.227704
  constraint.phase_velocity: -1.49021
  constraint.torque_q31: -0.978422
  constraint.torque_q32: -0.986629
  constraint.torque_q41: -0.993505
  constraint.torque_q42: -0.990319
  constraint.normal_force: -0.709533
  constraint.friction+: -0.204216
  constraint.friction-: -0.531522
  constraint.clearance: -4.51163e-07
  constraint.clearance_mid: -0.68899
  constraint.swing_descent: -3.41546
  constraint.impact_friction+: -0.889101
  constraint.impact_friction-: -0.247469
  constraint.liftoff: -0.304
