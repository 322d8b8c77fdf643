format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.1730247749020522
  theta_minus: 0.20220175514936783
bezier:
  degree: 5
  coefficients:
    q31: [-0.3135842118536914, -0.065025679827553723, 0.028329270602636344, -0.0027262199396263479, 0.081327079403686844, 0.12499194533614916]
    q32: [0.12499194533614916, 0.065342048999196378, -0.31513913279377426, -0.98414191452775368, -0.78402293682254498, -0.3135842118536914]
    q41: [0.24992367637912394, -0.030947237875651901, 1.2523729377517135e-16, 9.8434548343170711e-17, 4.858351483632858e-16, 0.13387431863469457]
    q42: [0.13387431863469457, 0.39169010976072582, 1.7999999999999998, 1.8, 1.3212749520668081, 0.24992367637912394]
properties:
  dtheta_plus: 0.89904191616698403
  step_length: 0.245
  step_duration: 0.66737102317918418
  speed: 0.36711213326716363
  max_abs_torque: 14.871074582851127
  min_normal_force_mg: 0.70464713401896917
  max_friction_ratio: 0.29298120232429331
  swing_clearance_mid: 0.17173257757351196
  cost_of_transport: 0.15660594457195889
  torque_cost: 69.943362587580921
  zero_dynamics_eigenvalue: 0.71357073949052041
  impact_friction_ratio: 0.20886012277058785
  liftoff_velocity: 0.39930896395396398
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.5 m) (step 0.245 m, degree 5, started from the neighbouring load's rabbit_0.24.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 69.942
  max_constraint_violation: 8.93051e-06
  feasible: true
  evaluations: 812
  seconds: 0.251804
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
  constraint.periodicity: -8.93051e-06
  constraint.eigenvalue: -0.186429
  constraint.phase_velocity: -2.65447
  constraint.torque_q31: -0.998278
  constraint.torque_q32: -0.997895
  constraint.torque_q41: -0.999368
  constraint.torque_q42: -0.990171
  constraint.normal_force: -0.504634
  constraint.friction+: -0.254984
  constraint.friction-: -0.376216
  constraint.clearance: 3.28412e-06
  constraint.clearance_mid: -3.1886
  constraint.swing_descent: -5.20941
  constraint.impact_friction+: -0.791775
  constraint.impact_friction-: -0.382878
  constraint.liftoff: -0.309517
