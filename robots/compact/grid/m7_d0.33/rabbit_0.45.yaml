format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.35314223208636364
  theta_minus: 0.35145073296446772
bezier:
  degree: 5
  coefficients:
    q31: [-0.66075004738796828, -0.5561534044369788, -0.092557500411248939, -0.22495655887252278, -0.38872725772816447, 0.036828063331077882]
    q32: [0.036828063331077882, 0.36835625141474471, 0.86488548241614949, -1.2695005194619935, -1.1303004462621598, -0.66075004738796828]
    q41: [0.18815196008010515, 0.33215327915529813, 3.2184541490232205e-19, 0, 0.52254022784456788, 0.20100240749010398]
    q42: [0.20100240749010398, -0.13174820666943857, 5.7343110648508085e-17, 1.549490630924315, 0.93223880787074331, 0.18815196008010515]
properties:
  dtheta_plus: 1.4679629011176691
  step_length: 0.45333333333333325
  step_duration: 0.84791710210709825
  speed: 0.53464346008210817
  max_abs_torque: 38.610841800953246
  min_normal_force_mg: 0.76156494394781538
  max_friction_ratio: 0.38533555333669289
  swing_clearance_mid: 0.050884107772618759
  cost_of_transport: 0.16232725269134035
  torque_cost: 421.96984151255305
  zero_dynamics_eigenvalue: 0.63187651660256694
  impact_friction_ratio: 0.35857204092482131
  liftoff_velocity: 0.43686712397847377
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.33 m) (step 0.453333 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 421.967
  max_constraint_violation: 4.57347e-06
  feasible: true
  evaluations: 530
  seconds: 0.177289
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
  constraint.periodicity: -4.57347e-06
  constraint.eigenvalue: -0.268123
  constraint.phase_velocity: -4.65341
  constraint.torque_q31: -0.933742
  constraint.torque_q32: -0.984231
  constraint.torque_q41: -0.991747
  constraint.torque_q42: -0.996522
  constraint.normal_force: -0.561563
  constraint.friction+: -0.16348
  constraint.friction-: -0.364458
  constraint.clearance: 4.09695e-07
  constraint.clearance_mid: -0.241076
  constraint.swing_descent: -1.85747
  constraint.impact_friction+: -0.902318
  constraint.impact_friction-: -0.22726
  constraint.liftoff: -0.188106
