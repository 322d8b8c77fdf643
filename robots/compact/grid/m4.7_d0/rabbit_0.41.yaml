format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.31147947675431187
  theta_minus: 0.3245283444792767
bezier:
  degree: 5
  coefficients:
    q31: [-0.67575745593018777, -0.61151908887909068, -0.18223309043133787, -0.1067554899093742, -0.17014295458449233, 0.034161536886912647]
    q32: [0.034161536886912647, 0.074505081353345021, 0.59706406743514961, -0.86579542152224864, -1.0843823012037348, -0.67575745593018777]
    q41: [0.19541246411336563, 0.28471619037101475, 1.2295695491321556e-17, 1.603036075602758e-16, 0.11115958902147365, 0.059958750395291541]
    q42: [0.059958750395291541, 0.14937589980565497, 2.6390724508612562e-21, 1.287187710490014, 1.0380977319536204, 0.19541246411336563]
properties:
  dtheta_plus: 1.1331390857046042
  step_length: 0.41166666666666663
  step_duration: 0.91353603750630075
  speed: 0.45062991471075636
  max_abs_torque: 25.53717735453905
  min_normal_force_mg: 0.65219170321473385
  max_friction_ratio: 0.48779367676451357
  swing_clearance_mid: 0.050422847742161325
  cost_of_transport: 0.10418147642313309
  torque_cost: 239.48382942737652
  zero_dynamics_eigenvalue: 0.58641812159957685
  impact_friction_ratio: 0.3282720628049019
  liftoff_velocity: 0.40498079789065972
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0 m) (step 0.411667 m, degree 5, started from the neighbouring load's rabbit_0.41.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 239.482
  max_constraint_violation: 3.56415e-06
  feasible: true
  evaluations: 483
  seconds: 0.158872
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
  constraint.periodicity: -3.56415e-06
  constraint.eigenvalue: -0.313582
  constraint.phase_velocity: -3.13975
  constraint.torque_q31: -0.971015
  constraint.torque_q32: -0.985068
  constraint.torque_q41: -0.995248
  constraint.torque_q42: -0.999242
  constraint.normal_force: -0.45219
  constraint.friction+: -0.0731792
  constraint.friction-: -0.401567
  constraint.clearance: 1.03836e-06
  constraint.clearance_mid: -0.229826
  constraint.swing_descent: -2.03392
  constraint.impact_friction+: -0.881966
  constraint.impact_friction-: -0.258173
  constraint.liftoff: -0.234688
