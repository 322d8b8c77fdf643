format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.27633266201970019
  theta_minus: 0.29342294516498468
bezier:
  degree: 5
  coefficients:
    q31: [-0.56095234493209367, -0.44168431736598446, -0.12348144557050088, -0.046609719718792943, -0.048809468240617916, 0.10030235967492396]
    q32: [0.10030235967492396, 0.10868628793072195, 0.50051914122834951, -0.8274550161125761, -0.97008700344466459, -0.56095234493209367]
    q41: [0.20401423745822081, 0.18504909891196511, 3.1093124207490724e-16, 0, 0.025305946383952109, 0.036324284450516324]
    q42: [0.036324284450516324, 0.18486345629722156, 2.5134376030568111e-21, 1.3859311422098584, 1.0939634881179356, 0.20401423745822081]
properties:
  dtheta_plus: 1.0734624223998626
  step_length: 0.37
  step_duration: 0.86257086673909844
  speed: 0.42895026283320298
  max_abs_torque: 18.369419451342093
  min_normal_force_mg: 0.73221642143646226
  max_friction_ratio: 0.41860405680709262
  swing_clearance_mid: 0.049598063457104657
  cost_of_transport: 0.094280842792470496
  torque_cost: 149.42556069427491
  zero_dynamics_eigenvalue: 0.63388337503234071
  impact_friction_ratio: 0.30301456852492148
  liftoff_velocity: 0.37579729830294728
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0 m) (step 0.37 m, degree 5, started from the neighbouring load's rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 149.424
  max_constraint_violation: 3.2767e-06
  feasible: true
  evaluations: 502
  seconds: 0.160543
  nlopt_status: 3
  settings.step_length: 0.37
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
  constraint.periodicity: -3.2767e-06
  constraint.eigenvalue: -0.266117
  constraint.phase_velocity: -3.07257
  constraint.torque_q31: -0.985003
  constraint.torque_q32: -0.991256
  constraint.torque_q41: -0.995816
  constraint.torque_q42: -0.998928
  constraint.normal_force: -0.532215
  constraint.friction+: -0.13282
  constraint.friction-: -0.417349
  constraint.clearance: 6.64464e-07
  constraint.clearance_mid: -0.209709
  constraint.swing_descent: -2.12781
  constraint.impact_friction+: -0.864211
  constraint.impact_friction-: -0.284224
  constraint.liftoff: -0.243856
