format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.17318927488532268
  theta_minus: 0.20198383066671244
bezier:
  degree: 5
  coefficients:
    q31: [-0.31196256348281454, -0.061266449932240785, 0.032240939350510679, -0.0085526748293463725, 0.079433516943090227, 0.12674588986940949]
    q32: [0.12674588986940949, 0.066479174675572364, -0.29642408748611609, -0.99819053169736238, -0.79188878313126976, -0.31196256348281454]
    q41: [0.24701167985042322, -0.036051352640865286, 4.3857708636679902e-17, 1.5705915684543207e-16, 7.7726053512124704e-17, 0.13061926139900759]
    q42: [0.13061926139900759, 0.39149274302819503, 1.7999999999999998, 1.7999999999999998, 1.3328881007179134, 0.24701167985042322]
properties:
  dtheta_plus: 0.89336546783934334
  step_length: 0.245
  step_duration: 0.68509002408083464
  speed: 0.35761723479875418
  max_abs_torque: 15.824429506935269
  min_normal_force_mg: 0.74960802799899029
  max_friction_ratio: 0.28602157164438552
  swing_clearance_mid: 0.17231875066823402
  cost_of_transport: 0.16505833323835065
  torque_cost: 76.809519761273137
  zero_dynamics_eigenvalue: 0.71707608672621881
  impact_friction_ratio: 0.20527354966900915
  liftoff_velocity: 0.3956399426629118
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.5 m) (step 0.245 m, degree 5, started from the neighbouring load's rabbit_0.24.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 76.8081
  max_constraint_violation: 9.2076e-06
  feasible: true
  evaluations: 979
  seconds: 0.309379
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
  constraint.periodicity: -9.2076e-06
  constraint.eigenvalue: -0.182924
  constraint.phase_velocity: -2.33967
  constraint.torque_q31: -0.998073
  constraint.torque_q32: -0.997205
  constraint.torque_q41: -0.999499
  constraint.torque_q42: -0.98887
  constraint.normal_force: -0.549594
  constraint.friction+: -0.274359
  constraint.friction-: -0.397791
  constraint.clearance: 2.72221e-06
  constraint.clearance_mid: -3.2029
  constraint.swing_descent: -5.18974
  constraint.impact_friction+: -0.788826
  constraint.impact_friction-: -0.386664
  constraint.liftoff: -0.303374
