format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.20445477084591368
  theta_minus: 0.23509720346994359
bezier:
  degree: 5
  coefficients:
    q31: [-0.36632628490493796, -0.12682784356096111, 0.012547829513107095, 0.0077877092314699407, 0.072810654873470368, 0.16983448076543334]
    q32: [0.16983448076543334, 0.16392883352572626, -0.11968332504349002, -0.95321203671972221, -0.84612413086601301, -0.36632628490493796]
    q41: [0.24407873573527619, 0.00084740207681210933, 6.4773790297043292e-17, 0.0054012572835917963, 4.2360333373179527e-16, 0.067061276591507485]
    q42: [0.067061276591507485, 0.24378806464139804, 1.5357894952951867, 1.8, 1.3370551540024855, 0.24407873573527619]
properties:
  dtheta_plus: 0.99259663944254528
  step_length: 0.28666666666666663
  step_duration: 0.71921093290779337
  speed: 0.3985849679838207
  max_abs_torque: 12.020154936651181
  min_normal_force_mg: 0.76954117755864082
  max_friction_ratio: 0.31454185265486284
  swing_clearance_mid: 0.15474024701240166
  cost_of_transport: 0.12369587806106319
  torque_cost: 67.963619242278881
  zero_dynamics_eigenvalue: 0.6968442876969223
  impact_friction_ratio: 0.24776791350488866
  liftoff_velocity: 0.38492638279270563
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.17 m) (step 0.286667 m, degree 5, started from the neighbouring load's rabbit_0.29.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 67.963
  max_constraint_violation: 3.8119e-06
  feasible: true
  evaluations: 590
  seconds: 0.192692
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
  constraint.periodicity: -3.8119e-06
  constraint.eigenvalue: -0.203156
  constraint.phase_velocity: -3.19903
  constraint.torque_q31: -0.995914
  constraint.torque_q32: -0.997302
  constraint.torque_q41: -0.998578
  constraint.torque_q42: -0.993578
  constraint.normal_force: -0.569538
  constraint.friction+: -0.248485
  constraint.friction-: -0.367484
  constraint.clearance: -3.66019e-07
  constraint.clearance_mid: -2.77415
  constraint.swing_descent: -3.88348
  constraint.impact_friction+: -0.822886
  constraint.impact_friction-: -0.341894
  constraint.liftoff: -0.283011
