format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.23984067848153967
  theta_minus: 0.26461458262661852
bezier:
  degree: 5
  coefficients:
    q31: [-0.44591804445178074, -0.24818760247622051, -0.021515237128264864, -0.012006645148769668, 0.034694610603256751, 0.16234480849899285]
    q32: [0.16234480849899285, 0.15978242091039005, 0.42090706511563925, -0.97081011357347879, -0.91405645754676934, -0.44591804445178074]
    q41: [0.23019139534418834, 0.06990257019876514, 1.1348909969928984e-19, 0.00041564011461860784, 1.4374012774748403e-16, 0.039961483461220387]
    q42: [0.039961483461220387, 0.21352934222058897, 0.23835160026957342, 1.7999999999999998, 1.267842879481436, 0.23019139534418834]
properties:
  dtheta_plus: 1.0232514527486576
  step_length: 0.32833333333333337
  step_duration: 0.81201879574478852
  speed: 0.40434203623597659
  max_abs_torque: 12.999452045885691
  min_normal_force_mg: 0.80588578822776302
  max_friction_ratio: 0.36030470699458805
  swing_clearance_mid: 0.078513240363391079
  cost_of_transport: 0.11064093627191986
  torque_cost: 96.152077257023407
  zero_dynamics_eigenvalue: 0.66397551425448698
  impact_friction_ratio: 0.27507197893783042
  liftoff_velocity: 0.37476261498029351
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.17 m) (step 0.328333 m, degree 5, started from the neighbouring load's rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 96.151
  max_constraint_violation: 4.13682e-06
  feasible: true
  evaluations: 553
  seconds: 0.169921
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
  constraint.periodicity: -4.13682e-06
  constraint.eigenvalue: -0.236024
  constraint.phase_velocity: -2.74081
  constraint.torque_q31: -0.992489
  constraint.torque_q32: -0.993288
  constraint.torque_q41: -0.997227
  constraint.torque_q42: -0.997216
  constraint.normal_force: -0.605884
  constraint.friction+: -0.193166
  constraint.friction-: -0.416329
  constraint.clearance: -3.16975e-07
  constraint.clearance_mid: -0.914957
  constraint.swing_descent: -2.94583
  constraint.impact_friction+: -0.843734
  constraint.impact_friction-: -0.313292
  constraint.liftoff: -0.25636
