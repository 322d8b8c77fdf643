format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.23994727088585494
  theta_minus: 0.26446626434829801
bezier:
  degree: 5
  coefficients:
    q31: [-0.46601928492206085, -0.26022956296866706, -0.050199071704068281, -0.028790228619966347, 0.021411931277053473, 0.14401515559030825]
    q32: [0.14401515559030825, 0.15111674512911372, 0.38651198879299559, -0.98511507340162385, -0.95570787939924207, -0.46601928492206085]
    q41: [0.22816285030121466, 0.050782728293895574, 4.5003941233902471e-17, 0.016456446145223392, 0, 0.034606464055124554]
    q42: [0.034606464055124554, 0.18750348409676751, 0.24512354667789535, 1.8, 1.3403022512987182, 0.22816285030121466]
properties:
  dtheta_plus: 1.0349214261853508
  step_length: 0.32833333333333337
  step_duration: 0.80095252389630212
  speed: 0.40992858320256959
  max_abs_torque: 13.002995339397016
  min_normal_force_mg: 0.90810536131835495
  max_friction_ratio: 0.34681363983914937
  swing_clearance_mid: 0.079615660122279608
  cost_of_transport: 0.11475142478302544
  torque_cost: 95.29266388323633
  zero_dynamics_eigenvalue: 0.6679700634413096
  impact_friction_ratio: 0.27042305816322476
  liftoff_velocity: 0.38160548608630912
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0 m) (step 0.328333 m, degree 5, started from the neighbouring load's rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 95.2918
  max_constraint_violation: 2.99893e-06
  feasible: true
  evaluations: 557
  seconds: 0.328426
  nlopt_status: 3
  settings.step_length: 0.328333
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
  constraint.periodicity: -2.99893e-06
  constraint.eigenvalue: -0.23203
  constraint.phase_velocity: -2.96872
  constraint.torque_q31: -0.992485
  constraint.torque_q32: -0.993904
  constraint.torque_q41: -0.997447
  constraint.torque_q42: -0.996801
  constraint.normal_force: -0.71013
  constraint.friction+: -0.230432
  constraint.friction-: -0.421914
  constraint.clearance: -3.41288e-07
  constraint.clearance_mid: -0.941845
  constraint.swing_descent: -3.01122
  constraint.impact_friction+: -0.840242
  constraint.impact_friction-: -0.318149
  constraint.liftoff: -0.26978
