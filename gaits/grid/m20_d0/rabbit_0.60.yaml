format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36750619223229197
  theta_minus: 0.40779666847330603
bezier:
  degree: 5
  coefficients:
    q31: [-1.1485124540649041, -1.5470809860305272, -0.608233206330688, 0.55443965185529875, -0.20458131397385382, -0.1982344118315626]
    q32: [-0.1982344118315626, -0.48165031081945675, -0.54517770443877023, -0.41913716336894707, -1.4999999999999996, -1.1485124540649041]
    q41: [0.36201252366522652, 0.73799894925416443, 1.1007003477055174e-15, 1.6949682939629756e-15, 0, 0.012062160609739527]
    q42: [0.012062160609739527, 0.12606071402583169, 1.3739315496100948, 1.8, 1.5839282148397804, 0.36201252366522652]
properties:
  dtheta_plus: 0.95802933921633293
  step_length: 0.59999999999999998
  step_duration: 1.2651460476859782
  speed: 0.47425354653514751
  max_abs_torque: 68.755084214182503
  min_normal_force_mg: 0.9540304040392904
  max_friction_ratio: 0.59999998318999526
  swing_clearance_mid: 0.17793304159537557
  cost_of_transport: 0.24430010453422504
  torque_cost: 1714.4574791342018
  zero_dynamics_eigenvalue: 0.45536286631649325
  impact_friction_ratio: 0.36599751491720478
  liftoff_velocity: 0.38922068295767709
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 20 kg at 0 m) (step 0.6 m, degree 5, started from the neighbouring load's rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1714.45
  max_constraint_violation: 2.31346e-06
  feasible: true
  evaluations: 1044
  seconds: 0.476048
  nlopt_status: 3
  settings.step_length: 0.6
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -2.31346e-06
  constraint.eigenvalue: -0.444637
  constraint.phase_velocity: -1.73252
  constraint.torque_q31: -0.791155
  constraint.torque_q32: -0.944977
  constraint.torque_q41: -0.970801
  constraint.torque_q42: -0.994175
  constraint.normal_force: -0.75403
  constraint.friction+: 4.20266e-07
  constraint.friction-: -0.666262
  constraint.clearance: -0.0823111
  constraint.clearance_mid: -2.55866
  constraint.swing_descent: -5.34036
  constraint.impact_friction+: -0.907148
  constraint.impact_friction-: -0.219747
  constraint.liftoff: -0.258964
