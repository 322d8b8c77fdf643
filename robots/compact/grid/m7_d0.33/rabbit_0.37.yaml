format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 7
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.27675232661500787
  theta_minus: 0.2928967902065181
bezier:
  degree: 5
  coefficients:
    q31: [-0.49787429405084971, -0.37656133455526164, -0.028438474877245594, -0.033027492236895814, 0.0064821516255324872, 0.16281736181771284]
    q32: [0.16281736181771284, 0.14282371696516366, 0.65346313077978757, -0.81677424475286364, -0.92511409615298679, -0.49787429405084971]
    q41: [0.19750482277994999, 0.18552359405664401, 9.167076800678682e-20, 0, 3.2200685757961185e-17, 0.030646568057151245]
    q42: [0.030646568057151245, 0.24270312835050131, 9.6388572917644053e-22, 1.3283249983717098, 1.0617574780301477, 0.19750482277994999]
properties:
  dtheta_plus: 1.0251219640971916
  step_length: 0.37
  step_duration: 0.94355364397958985
  speed: 0.39213456739933222
  max_abs_torque: 18.380324458152618
  min_normal_force_mg: 0.67070372670330491
  max_friction_ratio: 0.44722675373003923
  swing_clearance_mid: 0.048877107313762935
  cost_of_transport: 0.10163078610722373
  torque_cost: 179.916617098074
  zero_dynamics_eigenvalue: 0.63342691071241342
  impact_friction_ratio: 0.29776020654396135
  liftoff_velocity: 0.35906215460310464
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 7 kg at 0.33 m) (step 0.37 m, degree 5, started from the neighbouring load's rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 179.915
  max_constraint_violation: 4.44595e-06
  feasible: true
  evaluations: 515
  seconds: 0.162695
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
  constraint.periodicity: -4.44595e-06
  constraint.eigenvalue: -0.266573
  constraint.phase_velocity: -1.89766
  constraint.torque_q31: -0.984985
  constraint.torque_q32: -0.987509
  constraint.torque_q41: -0.994001
  constraint.torque_q42: -0.998465
  constraint.normal_force: -0.470701
  constraint.friction+: -0.102464
  constraint.friction-: -0.467259
  constraint.clearance: 8.61364e-07
  constraint.clearance_mid: -0.192125
  constraint.swing_descent: -2.21908
  constraint.impact_friction+: -0.860427
  constraint.impact_friction-: -0.289671
  constraint.liftoff: -0.223711
