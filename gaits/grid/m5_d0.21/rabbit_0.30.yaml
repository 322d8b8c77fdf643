format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.20999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1717989158555687
  theta_minus: 0.20790219746104871
bezier:
  degree: 5
  coefficients:
    q31: [-0.31732803469723453, -0.088102863332792047, -0.015551498796054814, 0.061963941682228386, 0.088081976642418972, 0.12488535899652826]
    q32: [0.12488535899652826, 0.10329391120106929, -0.38651942201785228, -0.78508111444883022, -0.67295862358082548, -0.31732803469723453]
    q41: [0.28352545816565261, 0.015650159330431568, 0, 0, 0, 0.15850089741136186]
    q42: [0.15850089741136186, 0.36615303112676761, 1.8, 1.7999999999999998, 1.1578956862937817, 0.28352545816565261]
properties:
  dtheta_plus: 0.8117837078493273
  step_length: 0.29999999999999993
  step_duration: 0.73391650209669268
  speed: 0.40876584617315948
  max_abs_torque: 15.462939890347236
  min_normal_force_mg: 0.68681266673967645
  max_friction_ratio: 0.32232005580002959
  swing_clearance_mid: 0.19816347009705115
  cost_of_transport: 0.15490796311960831
  torque_cost: 102.08355006571124
  zero_dynamics_eigenvalue: 0.69633983573225688
  impact_friction_ratio: 0.31251275042272281
  liftoff_velocity: 0.44879703982483071
provenance:
  command: rcbf gait grid --clearance-floor 0.06 --descent-rate 0.1 --out gaits/grid (load 5 kg at 0.21 m) (step 0.3 m, degree 5, started from the neighbouring load's rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: ac2c052-dirty
  date: 2026-12-17T05:56:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 102.083
  max_constraint_violation: 1.49046e-06
  feasible: true
  evaluations: 584
  seconds: 0.270882
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -1.49046e-06
  constraint.eigenvalue: -0.20366
  constraint.phase_velocity: -2.43616
  constraint.torque_q31: -0.994264
  constraint.torque_q32: -0.997994
  constraint.torque_q41: -0.997822
  constraint.torque_q42: -0.989373
  constraint.normal_force: -0.486811
  constraint.friction+: -0.221898
  constraint.friction-: -0.369879
  constraint.clearance: 4.58244e-11
  constraint.clearance_mid: -2.96327
  constraint.swing_descent: -5.53494
  constraint.impact_friction+: -0.870972
  constraint.impact_friction-: -0.2744
  constraint.liftoff: -0.429838
