format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 4.7000000000000002
  load_position: 0.33000000000000002
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.27627667310604875
  theta_minus: 0.29346196176072531
bezier:
  degree: 5
  coefficients:
    q31: [-0.5092974481778173, -0.39264445494081612, -0.052273387509229365, -0.029412887860412736, 0.0042002240401881304, 0.1545399296582235]
    q32: [0.1545399296582235, 0.13582461271887503, 0.59681500485307148, -0.82002659418903079, -0.92262049883252184, -0.5092974481778173]
    q41: [0.203724309153959, 0.19555842374146035, 9.3357625463071766e-20, 5.1173200803490286e-17, 0, 0.03126820818897548]
    q42: [0.03126820818897548, 0.23631564090655921, 7.2762066899485856e-17, 1.3657703980548208, 1.0576738344631187, 0.203724309153959]
properties:
  dtheta_plus: 1.0364470404231085
  step_length: 0.36999999999999994
  step_duration: 0.90662977174671933
  speed: 0.40810484227443283
  max_abs_torque: 17.836630065598062
  min_normal_force_mg: 0.65328428705290609
  max_friction_ratio: 0.44593188971440278
  swing_clearance_mid: 0.049153118847585608
  cost_of_transport: 0.09646477953569764
  torque_cost: 162.12402306156369
  zero_dynamics_eigenvalue: 0.63184693308264872
  impact_friction_ratio: 0.30092597808004251
  liftoff_velocity: 0.3618963810801703
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 4.7 kg at 0.33 m) (step 0.37 m, degree 5, started from the neighbouring load's rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 162.122
  max_constraint_violation: 4.2605e-06
  feasible: true
  evaluations: 515
  seconds: 0.164131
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
  constraint.periodicity: -4.2605e-06
  constraint.eigenvalue: -0.268153
  constraint.phase_velocity: -2.37851
  constraint.torque_q31: -0.98586
  constraint.torque_q32: -0.989411
  constraint.torque_q41: -0.994455
  constraint.torque_q42: -0.998768
  constraint.normal_force: -0.453282
  constraint.friction+: -0.100649
  constraint.friction-: -0.436673
  constraint.clearance: 6.47013e-07
  constraint.clearance_mid: -0.198857
  constraint.swing_descent: -2.23241
  constraint.impact_friction+: -0.86271
  constraint.impact_friction-: -0.286388
  constraint.liftoff: -0.22725
