format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 10
  load_position: 0.17999999999999999
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.38999562880295757
  theta_minus: 0.3847739946721187
bezier:
  degree: 5
  coefficients:
    q31: [-0.77456348540484277, -0.6229532880313603, -0.1532918748297864, -0.27056987839443603, -0.56278805946148069, -0.0190357702374018]
    q32: [-0.0190357702374018, 0.4295405476007611, 0.53797212606539702, -1.1245944904045402, -1.4065800802286865, -0.77456348540484277]
    q41: [0.22508949076892448, 0.32707315057156433, 0, 0, 0.72183326000705317, 0.26032294200202888]
    q42: [0.26032294200202888, -0.26480611098451445, 1.0747521528030981, 1.1999367022070042, 1.3980664924510684, 0.22508949076892448]
properties:
  dtheta_plus: 1.6793516294555255
  step_length: 0.495
  step_duration: 0.80330637294950902
  speed: 0.61620325279196153
  max_abs_torque: 44.052344400302786
  min_normal_force_mg: 0.79411728219640154
  max_friction_ratio: 0.37637797354970581
  swing_clearance_mid: 0.10470179043015926
  cost_of_transport: 0.2437030696402778
  torque_cost: 603.04564961683491
  zero_dynamics_eigenvalue: 0.65969858077974153
  impact_friction_ratio: 0.41706903610253859
  liftoff_velocity: 0.44835245509442795
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact/paper --design-load 10 (step 0.495 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: e4d74ab-dirty
  date: 2026-12-22T08:18:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 603.043
  max_constraint_violation: 3.92373e-06
  feasible: true
  evaluations: 2941
  seconds: 0.528163
  nlopt_status: 3
  settings.step_length: 0.495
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
  constraint.periodicity: -3.92373e-06
  constraint.eigenvalue: -0.240301
  constraint.phase_velocity: -7.43891
  constraint.torque_q31: -0.91375
  constraint.torque_q32: -0.964216
  constraint.torque_q41: -0.973877
  constraint.torque_q42: -0.983346
  constraint.normal_force: -0.594115
  constraint.friction+: -0.192984
  constraint.friction-: -0.332385
  constraint.clearance: -0.00249509
  constraint.clearance_mid: -1.5537
  constraint.swing_descent: -0.855019
  constraint.impact_friction+: -0.938699
  constraint.impact_friction-: -0.168835
  constraint.liftoff: -0.174206
