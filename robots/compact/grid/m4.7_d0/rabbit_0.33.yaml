format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.23959773373691604
  theta_minus: 0.2648765820522816
bezier:
  degree: 5
  coefficients:
    q31: [-0.46271634822080088, -0.2624987110010979, -0.049130294489024125, -0.022501100452630443, 0.026995472713548241, 0.14798186459700008]
    q32: [0.14798186459700008, 0.15122476964604234, 0.36473236717885249, -0.97718225604091868, -0.9341212490933678, -0.46271634822080088]
    q41: [0.23202533928649249, 0.063847429743417561, 4.4031710111007226e-21, 0.01132721714821869, 2.6560873655971543e-17, 0.037367656486433483]
    q42: [0.037367656486433483, 0.19651952842885737, 0.2826069532344439, 1.8, 1.3022087101099631, 0.23202533928649249]
properties:
  dtheta_plus: 1.0377843724796181
  step_length: 0.32833333333333331
  step_duration: 0.7905583796263459
  speed: 0.41531826338811145
  max_abs_torque: 12.888583677210812
  min_normal_force_mg: 0.84485665119280895
  max_friction_ratio: 0.35349597603105126
  swing_clearance_mid: 0.080671437988937333
  cost_of_transport: 0.11011829458537137
  torque_cost: 91.352885310540998
  zero_dynamics_eigenvalue: 0.66429147001222089
  impact_friction_ratio: 0.2742662231570227
  liftoff_velocity: 0.38149206010488912
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0 m) (step 0.328333 m, degree 5, started from the neighbouring load's rabbit_0.33.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 91.352
  max_constraint_violation: 3.23762e-06
  feasible: true
  evaluations: 539
  seconds: 0.169134
  nlopt_status: 3
  settings.step_length: 0.328333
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
  constraint.periodicity: -3.23762e-06
  constraint.eigenvalue: -0.235709
  constraint.phase_velocity: -3.13263
  constraint.torque_q31: -0.992617
  constraint.torque_q32: -0.994276
  constraint.torque_q41: -0.997419
  constraint.torque_q42: -0.997194
  constraint.normal_force: -0.644856
  constraint.friction+: -0.20826
  constraint.friction-: -0.404855
  constraint.clearance: -3.59251e-07
  constraint.clearance_mid: -0.967596
  constraint.swing_descent: -3.0075
  constraint.impact_friction+: -0.84313
  constraint.impact_friction-: -0.314133
  constraint.liftoff: -0.26628
