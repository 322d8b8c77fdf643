format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37049291013453961
  theta_minus: 0.40371072035385031
bezier:
  degree: 5
  coefficients:
    q31: [-0.82034867439275938, -0.93127368733913196, -0.2275856638994192, -0.017013938075681995, -0.072377897020965823, 0.10833736273580136]
    q32: [0.10833736273580136, 0.028812144532406964, 0.61683114683241391, -0.86652064425865938, -1.1847418455105012, -0.82034867439275938]
    q41: [0.3290253705324756, 0.61467424464106968, 0, 1.1864814008664612e-18, 0, 0.020060557252133973]
    q42: [0.020060557252133973, 0.20461414885062418, 0, 1.8, 1.268371082923301, 0.3290253705324756]
properties:
  dtheta_plus: 0.9310974370951689
  step_length: 0.59999999999999998
  step_duration: 1.089352982458454
  speed: 0.55078565869982632
  max_abs_torque: 43.206929813579208
  min_normal_force_mg: 0.45974480619141744
  max_friction_ratio: 0.5999999927689964
  swing_clearance_mid: 0.10448766432904577
  cost_of_transport: 0.17897555115399427
  torque_cost: 812.88680741519829
  zero_dynamics_eigenvalue: 0.47542464362445563
  impact_friction_ratio: 0.46859231882765795
  liftoff_velocity: 0.42168166599419299
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.63 m) (step 0.6 m, degree 5, started from the neighbouring load's rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 812.885
  max_constraint_violation: 2.26678e-06
  feasible: true
  evaluations: 859
  seconds: 0.405974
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
  constraint.periodicity: -2.26678e-06
  constraint.eigenvalue: -0.424575
  constraint.phase_velocity: -3.55906
  constraint.torque_q31: -0.917284
  constraint.torque_q32: -0.947969
  constraint.torque_q41: -0.992508
  constraint.torque_q42: -0.997373
  constraint.normal_force: -0.259744
  constraint.friction+: 2.96201e-07
  constraint.friction-: -0.438534
  constraint.clearance: -0.111116
  constraint.clearance_mid: -1.08975
  constraint.swing_descent: -3.24627
  constraint.impact_friction+: -0.967625
  constraint.impact_friction-: -0.118991
  constraint.liftoff: -0.236397
