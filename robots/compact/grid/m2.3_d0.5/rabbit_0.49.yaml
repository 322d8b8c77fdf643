format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.39107998091399215
  theta_minus: 0.38298795154776449
bezier:
  degree: 5
  coefficients:
    q31: [-0.75435646571089099, -0.67864765217784584, -0.18194736108270551, -0.27368950246237589, -0.50622125583694288, -0.012162334203673575]
    q32: [-0.012162334203673575, 0.40505352658721744, 0.80589990358195318, -1.4088070046584129, -1.2042128287887961, -0.75435646571089099]
    q41: [0.19774279098095429, 0.42816234186332613, 0, 2.3770726320627799e-16, 0.6774856060629022, 0.25611509517307662]
    q42: [0.25611509517307662, -0.21443213376021814, 3.7302700189144254e-16, 1.673070932963731, 0.87053629275879796, 0.19774279098095429]
properties:
  dtheta_plus: 1.6645888986403417
  step_length: 0.495
  step_duration: 0.80687250780174169
  speed: 0.61347981894758952
  max_abs_torque: 41.535207421223454
  min_normal_force_mg: 0.79065611595037666
  max_friction_ratio: 0.37636845167752392
  swing_clearance_mid: 0.051067358339901892
  cost_of_transport: 0.17388038878124154
  torque_cost: 435.03989035191887
  zero_dynamics_eigenvalue: 0.64354958858206379
  impact_friction_ratio: 0.39625857275055065
  liftoff_velocity: 0.44523978180059121
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.5 m) (step 0.495 m, degree 5, started from the neighbouring load's rabbit_0.49.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 435.037
  max_constraint_violation: 4.51327e-06
  feasible: true
  evaluations: 667
  seconds: 0.211665
  nlopt_status: 3
  settings.step_length: 0.495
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
  constraint.periodicity: -4.51327e-06
  constraint.eigenvalue: -0.25645
  constraint.phase_velocity: -7.01374
  constraint.torque_q31: -0.923325
  constraint.torque_q32: -0.988174
  constraint.torque_q41: -0.980574
  constraint.torque_q42: -0.996164
  constraint.normal_force: -0.590655
  constraint.friction+: -0.176816
  constraint.friction-: -0.238347
  constraint.clearance: 6.58166e-07
  constraint.clearance_mid: -0.245545
  constraint.swing_descent: -1.75656
  constraint.impact_friction+: -0.926193
  constraint.impact_friction-: -0.189413
  constraint.liftoff: -0.175205
