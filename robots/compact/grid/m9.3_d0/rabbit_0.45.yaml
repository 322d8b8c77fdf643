format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 9.3000000000000007
  load_position: 0
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.352008529205457
  theta_minus: 0.35194453334150161
bezier:
  degree: 5
  coefficients:
    q31: [-0.79868508322751997, -0.67509567944074844, -0.24183851245607285, -0.31758057510718674, -0.50661111411580739, -0.095025655527487263]
    q32: [-0.095025655527487263, 0.22625183076549849, 0.69327085478588413, -1.3287205027352018, -1.27922011473049, -0.79868508322751997]
    q41: [0.17549857582765938, 0.2717272099191777, 4.2571304619422094e-16, 7.0874208531917901e-16, 0.50374715263772296, 0.17603656122442818]
    q42: [0.17603656122442818, -0.15348036740325194, 0, 1.5086731480450637, 0.99524719964408515, 0.17549857582765938]
properties:
  dtheta_plus: 1.4518252056390675
  step_length: 0.45333333333333342
  step_duration: 0.83139087117138544
  speed: 0.54527100194714784
  max_abs_torque: 35.804222108847064
  min_normal_force_mg: 0.85810802557351329
  max_friction_ratio: 0.40246281660304101
  swing_clearance_mid: 0.050325181376733363
  cost_of_transport: 0.15152635007907334
  torque_cost: 399.34581595324687
  zero_dynamics_eigenvalue: 0.6288830599610391
  impact_friction_ratio: 0.35650518819387683
  liftoff_velocity: 0.45861985532635496
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 9.3 kg at 0 m) (step 0.453333 m, degree 5, started from the neighbouring load's rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 399.343
  max_constraint_violation: 3.18268e-06
  feasible: true
  evaluations: 788
  seconds: 0.331421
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
  constraint.periodicity: -3.18268e-06
  constraint.eigenvalue: -0.271117
  constraint.phase_velocity: -5.35457
  constraint.torque_q31: -0.943024
  constraint.torque_q32: -0.98704
  constraint.torque_q41: -0.992448
  constraint.torque_q42: -0.997009
  constraint.normal_force: -0.658107
  constraint.friction+: -0.169508
  constraint.friction-: -0.360865
  constraint.clearance: 8.2642e-07
  constraint.clearance_mid: -0.227443
  constraint.swing_descent: -1.75412
  constraint.impact_friction+: -0.900963
  constraint.impact_friction-: -0.229356
  constraint.liftoff: -0.220646
