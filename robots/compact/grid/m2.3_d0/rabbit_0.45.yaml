format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.35091550679063221
  theta_minus: 0.35358173780706559
bezier:
  degree: 5
  coefficients:
    q31: [-0.76211519913318815, -0.67565996278687002, -0.22163558120171531, -0.25501856350404467, -0.43304143212114166, -0.046396446245621059]
    q32: [-0.046396446245621059, 0.24526440450119941, 0.66125053163782099, -1.2389219621106062, -1.1980907716312434, -0.76211519913318815]
    q41: [0.20199013350176639, 0.35156239875172862, 1.0177609081028771e-16, 9.6899510374707891e-17, 0.475472755322709, 0.1814330890657346]
    q42: [0.1814330890657346, -0.10495260668077175, 0, 1.5152440619565251, 0.96196258628096076, 0.20199013350176639]
properties:
  dtheta_plus: 1.4329962559868998
  step_length: 0.45333333333333337
  step_duration: 0.82738054328025135
  speed: 0.54791393998224558
  max_abs_torque: 34.113877364130595
  min_normal_force_mg: 0.71284264610653536
  max_friction_ratio: 0.40696218511814558
  swing_clearance_mid: 0.049976773889899628
  cost_of_transport: 0.13437251807463227
  torque_cost: 320.76220918603707
  zero_dynamics_eigenvalue: 0.60634247979585731
  impact_friction_ratio: 0.36168178146102148
  liftoff_velocity: 0.44563596190065058
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0 m) (step 0.453333 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 320.76
  max_constraint_violation: 3.93873e-06
  feasible: true
  evaluations: 770
  seconds: 0.247056
  nlopt_status: 3
  settings.step_length: 0.453333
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
  constraint.periodicity: -3.93873e-06
  constraint.eigenvalue: -0.293658
  constraint.phase_velocity: -5.42693
  constraint.torque_q31: -0.948277
  constraint.torque_q32: -0.989636
  constraint.torque_q41: -0.994678
  constraint.torque_q42: -0.997906
  constraint.normal_force: -0.512841
  constraint.friction+: -0.137605
  constraint.friction-: -0.30746
  constraint.clearance: 8.08137e-07
  constraint.clearance_mid: -0.218946
  constraint.swing_descent: -1.85236
  constraint.impact_friction+: -0.904349
  constraint.impact_friction-: -0.22411
  constraint.liftoff: -0.207366
