format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.31210129665608732
  theta_minus: 0.32383823200960488
bezier:
  degree: 5
  coefficients:
    q31: [-0.68776211035065671, -0.60992206626567158, -0.18760733674335275, -0.12708371555089237, -0.20551310032021763, 0.014635756146211987]
    q32: [0.014635756146211987, 0.081843525630500846, 0.6154419224403932, -0.88937804789118791, -1.1132383071755863, -0.68776211035065671]
    q41: [0.18861872334245358, 0.26221265695893275, 6.2128356522796851e-17, 0, 0.1413944705853572, 0.066822759910153351]
    q42: [0.066822759910153351, 0.11500335386308205, 3.8968984707648861e-18, 1.278052157455198, 1.0571854072771096, 0.18861872334245358]
properties:
  dtheta_plus: 1.1503497198985866
  step_length: 0.41166666666666657
  step_duration: 0.91989160828046035
  speed: 0.44751649320531245
  max_abs_torque: 26.805374666606095
  min_normal_force_mg: 0.71661682744429811
  max_friction_ratio: 0.46977291902564311
  swing_clearance_mid: 0.050615112109167304
  cost_of_transport: 0.10978835740074512
  torque_cost: 256.97269314386983
  zero_dynamics_eigenvalue: 0.59195592003662845
  impact_friction_ratio: 0.32636762749833959
  liftoff_velocity: 0.41200252654654956
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0 m) (step 0.411667 m, degree 5, started from the neighbouring load's rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 256.971
  max_constraint_violation: 3.18394e-06
  feasible: true
  evaluations: 464
  seconds: 0.145725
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
  constraint.periodicity: -3.18394e-06
  constraint.eigenvalue: -0.308044
  constraint.phase_velocity: -2.99807
  constraint.torque_q31: -0.968065
  constraint.torque_q32: -0.983813
  constraint.torque_q41: -0.996034
  constraint.torque_q42: -0.999036
  constraint.normal_force: -0.516615
  constraint.friction+: -0.0933222
  constraint.friction-: -0.420535
  constraint.clearance: 6.14142e-07
  constraint.clearance_mid: -0.234515
  constraint.swing_descent: -1.97584
  constraint.impact_friction+: -0.880652
  constraint.impact_friction-: -0.260129
  constraint.liftoff: -0.239108
