format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.31144500163476085
  theta_minus: 0.32433964324184861
bezier:
  degree: 5
  coefficients:
    q31: [-0.61539858335372766, -0.56511130806140075, -0.095290520994987846, -0.039145204534265801, -0.069527346849698857, 0.10499243044253134]
    q32: [0.10499243044253134, 0.0585304766068966, 0.72159451866528834, -0.75627318476985039, -1.037009379284026, -0.61539858335372766]
    q41: [0.18773410552746325, 0.28086493707729326, 0, 0, 0.01496215558506828, 0.032667916524425224]
    q42: [0.032667916524425224, 0.26082390930627802, 0, 1.227707469568118, 1.0301012760063015, 0.18773410552746325]
properties:
  dtheta_plus: 1.0554549532227042
  step_length: 0.41166666666666668
  step_duration: 0.99224333664712683
  speed: 0.4148847882997358
  max_abs_torque: 24.92579244255716
  min_normal_force_mg: 0.59937846187276467
  max_friction_ratio: 0.54322195847858967
  swing_clearance_mid: 0.052621896616514896
  cost_of_transport: 0.10481948990192796
  torque_cost: 269.41081182079807
  zero_dynamics_eigenvalue: 0.58634799798941983
  impact_friction_ratio: 0.32558163544874225
  liftoff_velocity: 0.38113791778374684
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.17 m) (step 0.411667 m, degree 5, started from the neighbouring load's rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 269.409
  max_constraint_violation: 3.89645e-06
  feasible: true
  evaluations: 483
  seconds: 0.166103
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
  constraint.periodicity: -3.89645e-06
  constraint.eigenvalue: -0.313652
  constraint.phase_velocity: -2.12586
  constraint.torque_q31: -0.972387
  constraint.torque_q32: -0.979496
  constraint.torque_q41: -0.990418
  constraint.torque_q42: -0.999243
  constraint.normal_force: -0.399376
  constraint.friction+: -0.0340303
  constraint.friction-: -0.444208
  constraint.clearance: 9.86256e-07
  constraint.clearance_mid: -0.283461
  constraint.swing_descent: -2.09327
  constraint.impact_friction+: -0.880109
  constraint.impact_friction-: -0.260937
  constraint.liftoff: -0.223216
