format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34427027654471593
  theta_minus: 0.26527556522452672
bezier:
  degree: 5
  coefficients:
    q31: [-1.0963920431611824, -1.7390568805532083, -0.70512081633111101, 0.35160662093028339, 0.34604273748578873, -0.068727766613728036]
    q32: [-0.068727766613728036, -0.7459403175545497, 1.0928653273944209, -1.5, -1.4999985, -1.0963920431611824]
    q41: [0.94282325659476751, 1.069077116891247, 6.2534854309008892e-21, 0, 9.6614695546193632e-22, 0.1065863870383439]
    q42: [0.1065863870383439, 0.27314957626922037, 1.8, 1.0935273052504861, 1.8, 0.94282325659476751]
properties:
  dtheta_plus: 0.4722818863545083
  step_length: 0.44999999999999996
  step_height: 0.10000000000000001
  step_duration: 1.4117965976058089
  speed: 0.31874279960947005
  max_abs_torque: 91.113622630969928
  min_normal_force_mg: 1.0447780932919002
  max_friction_ratio: 0.34154878979158981
  swing_clearance_mid: 0.18640603678981243
  cost_of_transport: 0.62982102752188662
  torque_cost: 6306.7564811069969
  zero_dynamics_eigenvalue: 0.53783013802844037
  impact_friction_ratio: 0.21339646943167451
  liftoff_velocity: 0.13047887474471731
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6306.76
  max_constraint_violation: 1.75454e-07
  feasible: true
  evaluations: 3171
  seconds: 0.886953
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: 1.702e-07
  constraint.eigenvalue: -0.36217
  constraint.phase_velocity: -0.745103
  constraint.torque_q31: -0.842701
  constraint.torque_q32: -0.854886
  constraint.torque_q41: -0.631036
  constraint.torque_q42: -0.978977
  constraint.normal_force: -0.844778
  constraint.friction+: -0.402025
  constraint.friction-: -0.248083
  constraint.torso: -1.18961e-07
  constraint.clearance: 1.75454e-07
  constraint.corner_current_back: -3.05982
  constraint.corner_target_near: -2.88107
  constraint.clearance_mid: -2.72812
  constraint.swing_descent: -22.343
  constraint.impact_friction+: -0.280293
  constraint.impact_friction-: -0.697688
  constraint.liftoff: -0.215898
