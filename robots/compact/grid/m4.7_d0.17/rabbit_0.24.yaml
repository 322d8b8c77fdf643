format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.17334799982767418
  theta_minus: 0.20194938687322822
bezier:
  degree: 5
  coefficients:
    q31: [-0.31823861135099962, -0.069504726603774741, 0.02857053465795047, 0.01332717407019164, 0.079704161586700809, 0.11774501481125953]
    q32: [0.11774501481125953, 0.063246709016137867, -0.33062979819906568, -0.94518205745702943, -0.78665863099714484, -0.31823861135099962]
    q41: [0.25197309283959463, -0.031022789877086621, 0, 0, 0, 0.14080659634349998]
    q42: [0.14080659634349998, 0.38689988489150895, 1.8, 1.8, 1.3370185976522677, 0.25197309283959463]
properties:
  dtheta_plus: 0.9034576558319849
  step_length: 0.24500000000000002
  step_duration: 0.64000661649243995
  speed: 0.38280854242214551
  max_abs_torque: 13.772649530812936
  min_normal_force_mg: 0.65129078932035867
  max_friction_ratio: 0.30102247503668511
  swing_clearance_mid: 0.17255660212105747
  cost_of_transport: 0.14585919688159693
  torque_cost: 60.522911664789099
  zero_dynamics_eigenvalue: 0.70684880271349693
  impact_friction_ratio: 0.21530159414592073
  liftoff_velocity: 0.40326783724888104
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.17 m) (step 0.245 m, degree 5, started from the neighbouring load's rabbit_0.24.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 60.5224
  max_constraint_violation: 4.02916e-06
  feasible: true
  evaluations: 598
  seconds: 0.188464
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
  constraint.periodicity: -4.02916e-06
  constraint.eigenvalue: -0.193151
  constraint.phase_velocity: -3.29255
  constraint.torque_q31: -0.997482
  constraint.torque_q32: -0.998285
  constraint.torque_q41: -0.99924
  constraint.torque_q42: -0.991569
  constraint.normal_force: -0.451285
  constraint.friction+: -0.238777
  constraint.friction-: -0.349336
  constraint.clearance: -3.96257e-07
  constraint.clearance_mid: -3.2087
  constraint.swing_descent: -5.25702
  constraint.impact_friction+: -0.797038
  constraint.impact_friction-: -0.376081
  constraint.liftoff: -0.326749
