format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.35396014469908071
  theta_minus: 0.35066556653155956
bezier:
  degree: 5
  coefficients:
    q31: [-0.64406572945613871, -0.53032194701423896, -0.06811996797033143, -0.22957815088774736, -0.39303207148365721, 0.046941877443318236]
    q32: [0.046941877443318236, 0.39574363993232692, 0.91207173485396564, -1.2971992500985001, -1.1275279099170052, -0.64406572945613871]
    q41: [0.18275093363402145, 0.31952513163580243, 1.3247595201891709e-17, 5.9021631460781517e-16, 0.54306624426721395, 0.20769766232357528]
    q42: [0.20769766232357528, -0.14776238006344006, 0, 1.561941492425462, 0.92986284623928517, 0.18275093363402145]
properties:
  dtheta_plus: 1.4911000678952577
  step_length: 0.45333333333333337
  step_duration: 0.84703354771875516
  speed: 0.53520115531935919
  max_abs_torque: 40.475767995096163
  min_normal_force_mg: 0.79601589595221967
  max_friction_ratio: 0.37615229229534569
  swing_clearance_mid: 0.051009018869149714
  cost_of_transport: 0.17510145742973682
  torque_cost: 470.78730622211009
  zero_dynamics_eigenvalue: 0.64336737003044642
  impact_friction_ratio: 0.35744084740480003
  liftoff_velocity: 0.43528745257595319
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0.33 m) (step 0.453333 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 470.784
  max_constraint_violation: 4.7282e-06
  feasible: true
  evaluations: 532
  seconds: 0.178355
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
  constraint.periodicity: -4.7282e-06
  constraint.eigenvalue: -0.256633
  constraint.phase_velocity: -4.58775
  constraint.torque_q31: -0.927186
  constraint.torque_q32: -0.98188
  constraint.torque_q41: -0.989817
  constraint.torque_q42: -0.995868
  constraint.normal_force: -0.596013
  constraint.friction+: -0.178186
  constraint.friction-: -0.387973
  constraint.clearance: 6.46454e-07
  constraint.clearance_mid: -0.244122
  constraint.swing_descent: -1.84216
  constraint.impact_friction+: -0.901577
  constraint.impact_friction-: -0.228407
  constraint.liftoff: -0.183004
