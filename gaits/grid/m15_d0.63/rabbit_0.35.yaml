format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.63
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20317972677195054
  theta_minus: 0.24006239051607287
bezier:
  degree: 5
  coefficients:
    q31: [-0.35431238507371182, -0.11906811899687603, 0.014308978608504018, -0.015103028924327484, 0.081080990172931411, 0.18264214058961448]
    q32: [0.18264214058961448, 0.2062009012140408, -0.047804756061652097, -0.94161269773367673, -0.7574674726687799, -0.35431238507371182]
    q41: [0.27050217208521538, 0.030421962326921098, 6.7122783412783663e-20, 9.9055504325710945e-17, 1.3865567083418215e-19, 0.083077355334609554]
    q42: [0.083077355334609554, 0.23848136592386851, 1.3259901269536114, 1.8, 1.1888788067193445, 0.27050217208521538]
properties:
  dtheta_plus: 0.90116857378511983
  step_length: 0.35000000000000003
  step_duration: 0.89270787013775543
  speed: 0.39206554765333351
  max_abs_torque: 19.801368526482534
  min_normal_force_mg: 0.99012032866479316
  max_friction_ratio: 0.31369161303206911
  swing_clearance_mid: 0.15890809023943908
  cost_of_transport: 0.19279876347174874
  torque_cost: 196.00188154039546
  zero_dynamics_eigenvalue: 0.6975606426877401
  impact_friction_ratio: 0.29805418819836493
  liftoff_velocity: 0.44288591028592905
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 15 kg at 0.63 m) (step 0.35 m, degree 5, started from the neighbouring load's rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:57:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 195.999
  max_constraint_violation: 8.20382e-06
  feasible: true
  evaluations: 520
  seconds: 0.244706
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -8.20382e-06
  constraint.eigenvalue: -0.202439
  constraint.phase_velocity: -1.31541
  constraint.torque_q31: -0.990868
  constraint.torque_q32: -0.993357
  constraint.torque_q41: -0.997815
  constraint.torque_q42: -0.982573
  constraint.normal_force: -0.79011
  constraint.friction+: -0.297248
  constraint.friction-: -0.476394
  constraint.clearance: -5.16378e-07
  constraint.clearance_mid: -2.17816
  constraint.swing_descent: -4.5308
  constraint.impact_friction+: -0.860639
  constraint.impact_friction-: -0.289366
  constraint.liftoff: -0.339353
