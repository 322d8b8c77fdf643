format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.5
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.27632217650160812
  theta_minus: 0.29340731538203341
bezier:
  degree: 5
  coefficients:
    q31: [-0.4933832570030815, -0.37651305356642151, -0.038854016056597676, -0.039900751970833044, 0.02032983297610166, 0.17020954380722866]
    q32: [0.17020954380722866, 0.15433283134525377, 0.62822771633553864, -0.85214553628544265, -0.90145919874379921, -0.4933832570030815]
    q41: [0.2031159808609258, 0.20369399620314541, 4.1755100326750181e-17, 3.5815782998809751e-17, 1.2762614376359111e-17, 0.031090988878437757]
    q42: [0.031090988878437757, 0.24055305950545916, 1.440683469421515e-17, 1.3734705251004531, 1.0383352780956783, 0.2031159808609258]
properties:
  dtheta_plus: 1.0368140342729404
  step_length: 0.37
  step_duration: 0.917725172371752
  speed: 0.4031708087986503
  max_abs_torque: 17.33114118648939
  min_normal_force_mg: 0.65067713048318365
  max_friction_ratio: 0.44220685929851544
  swing_clearance_mid: 0.04904842899279821
  cost_of_transport: 0.097354657596436217
  torque_cost: 168.29466622887961
  zero_dynamics_eigenvalue: 0.63255646880687977
  impact_friction_ratio: 0.29921674475476884
  liftoff_velocity: 0.36007175610423336
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.5 m) (step 0.37 m, degree 5, started from the neighbouring load's rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 168.293
  max_constraint_violation: 4.88524e-06
  feasible: true
  evaluations: 516
  seconds: 0.168439
  nlopt_status: 3
  settings.step_length: 0.37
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
  constraint.periodicity: -4.88524e-06
  constraint.eigenvalue: -0.267444
  constraint.phase_velocity: -2.19244
  constraint.torque_q31: -0.98665
  constraint.torque_q32: -0.988159
  constraint.torque_q41: -0.994763
  constraint.torque_q42: -0.998868
  constraint.normal_force: -0.450674
  constraint.friction+: -0.102671
  constraint.friction-: -0.443751
  constraint.clearance: 8.07562e-07
  constraint.clearance_mid: -0.196303
  constraint.swing_descent: -2.26483
  constraint.impact_friction+: -0.861479
  constraint.impact_friction-: -0.28816
  constraint.liftoff: -0.223233
