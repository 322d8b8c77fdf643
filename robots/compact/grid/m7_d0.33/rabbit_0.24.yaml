format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.1733883320076077
  theta_minus: 0.20184057534961353
bezier:
  degree: 5
  coefficients:
    q31: [-0.31538138281581241, -0.065104163998071285, 0.03341696932623428, 0.000266630817025169, 0.076254187903278869, 0.12146564694017586]
    q32: [0.12146564694017586, 0.064567933068320815, -0.31021055027668915, -0.96863286656904102, -0.79142110532390042, -0.31538138281581241]
    q41: [0.24883040430362111, -0.033997484929321725, 1.567807298762383e-20, 2.3854663831993208e-16, 1.0715903190184652e-15, 0.13595326847598227]
    q42: [0.13595326847598227, 0.38982200919355797, 1.8, 1.7999999999999998, 1.3347816915429125, 0.24883040430362111]
properties:
  dtheta_plus: 0.89634221111353041
  step_length: 0.245
  step_duration: 0.66068558190202087
  speed: 0.37082692087010505
  max_abs_torque: 14.874275709129421
  min_normal_force_mg: 0.70455971859939359
  max_friction_ratio: 0.29725221893480785
  swing_clearance_mid: 0.17268305564145064
  cost_of_transport: 0.15496733610925287
  torque_cost: 68.183566228247557
  zero_dynamics_eigenvalue: 0.71159202223834284
  impact_friction_ratio: 0.21120042603067959
  liftoff_velocity: 0.39841038774131893
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.33 m) (step 0.245 m, degree 5, started from the neighbouring load's rabbit_0.24.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 68.1829
  max_constraint_violation: 4.84156e-06
  feasible: true
  evaluations: 575
  seconds: 0.18471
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
  constraint.periodicity: -4.84156e-06
  constraint.eigenvalue: -0.188408
  constraint.phase_velocity: -2.82316
  constraint.torque_q31: -0.99781
  constraint.torque_q32: -0.998004
  constraint.torque_q41: -0.999245
  constraint.torque_q42: -0.990167
  constraint.normal_force: -0.504553
  constraint.friction+: -0.250567
  constraint.friction-: -0.374582
  constraint.clearance: -4.09743e-07
  constraint.clearance_mid: -3.21178
  constraint.swing_descent: -5.18625
  constraint.impact_friction+: -0.793692
  constraint.impact_friction-: -0.380408
  constraint.liftoff: -0.314666
