format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.31193966606814466
  theta_minus: 0.32370309749110165
bezier:
  degree: 5
  coefficients:
    q31: [-0.565094637989904, -0.5166285313503135, -0.020242145846226446, -0.051042032405597036, -0.02723157819715312, 0.1526636282604894]
    q32: [0.1526636282604894, 0.08490129810256386, 0.88004890591284368, -0.80258186982535096, -0.99410490755577585, -0.565094637989904]
    q41: [0.17882239583600626, 0.28704152457015986, 0, 4.5498621294386489e-20, 1.721731195382026e-17, 0.028316658075959907]
    q42: [0.028316658075959907, 0.30817662985834521, 0, 1.237439640043583, 0.98936945183210601, 0.17882239583600626]
properties:
  dtheta_plus: 1.0179944857634959
  step_length: 0.41166666666666668
  step_duration: 1.0556233928660226
  speed: 0.38997493750966405
  max_abs_torque: 25.52567635468986
  min_normal_force_mg: 0.55800537457622523
  max_friction_ratio: 0.57581939872836174
  swing_clearance_mid: 0.055535444883533236
  cost_of_transport: 0.1121508890716046
  torque_cost: 321.60372390029255
  zero_dynamics_eigenvalue: 0.58711696367147947
  impact_friction_ratio: 0.32252147689213473
  liftoff_velocity: 0.36675779469926612
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.33 m) (step 0.411667 m, degree 5, started from the neighbouring load's rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 321.601
  max_constraint_violation: 4.92353e-06
  feasible: true
  evaluations: 481
  seconds: 0.159405
  nlopt_status: 3
  settings.step_length: 0.411667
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
  constraint.periodicity: -4.92353e-06
  constraint.eigenvalue: -0.312883
  constraint.phase_velocity: -1.40193
  constraint.torque_q31: -0.971041
  constraint.torque_q32: -0.97877
  constraint.torque_q41: -0.988429
  constraint.torque_q42: -0.998903
  constraint.normal_force: -0.358002
  constraint.friction+: -0.0134909
  constraint.friction-: -0.489279
  constraint.clearance: 9.47619e-07
  constraint.clearance_mid: -0.354523
  constraint.swing_descent: -2.15478
  constraint.impact_friction+: -0.877987
  constraint.impact_friction-: -0.264083
  constraint.liftoff: -0.207639
