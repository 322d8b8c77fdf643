format: rcbf-gait-1
model:
  file: models/compact.urdf
  load_mass: 2.3000000000000003
  load_position: 0.17000000000000001
  rotor_inertia: false
  femur_length: 0.29999999999999999
  tibia_length: 0.35999999999999999
phase:
  theta_plus: -0.2756853861560622
  theta_minus: 0.29416379572777729
bezier:
  degree: 5
  coefficients:
    q31: [-0.53711896086493405, -0.42702223179731363, -0.096023958299533044, -0.027013389813017707, -0.01037149718498933, 0.13054571503216944]
    q32: [0.13054571503216944, 0.11306114978055029, 0.51303298515384266, -0.81753404731535673, -0.93386743208763134, -0.53711896086493405]
    q41: [0.21118141791700584, 0.20507919209763686, 1.276799694510258e-16, 9.0905709139556157e-19, 6.3109839190805597e-17, 0.031917938739381854]
    q42: [0.031917938739381854, 0.2247007026271241, 0, 1.4046401511538766, 1.0622247789300436, 0.21118141791700584]
properties:
  dtheta_plus: 1.0541897607323258
  step_length: 0.37
  step_duration: 0.86067160302536749
  speed: 0.42989683719017113
  max_abs_torque: 17.356363791183107
  min_normal_force_mg: 0.64402093077786737
  max_friction_ratio: 0.44213333344099437
  swing_clearance_mid: 0.049676292106074549
  cost_of_transport: 0.090648648490682465
  torque_cost: 142.71222920750708
  zero_dynamics_eigenvalue: 0.62925835705521926
  impact_friction_ratio: 0.30550598353879371
  liftoff_velocity: 0.3670451636228369
provenance:
  command: rcbf robot init --model models/compact.urdf --out robots/compact --adaptive (load 2.3 kg at 0.17 m) (step 0.37 m, degree 5, started from the neighbouring load's rabbit_0.37.yaml)
  rcbf_version: 0.1.0
  git: 635a951
  date: 2026-12-22T07:45:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 142.711
  max_constraint_violation: 3.76422e-06
  feasible: true
  evaluations: 499
  seconds: 0.169322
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
  constraint.periodicity: -3.76422e-06
  constraint.eigenvalue: -0.270742
  constraint.phase_velocity: -3.11457
  constraint.torque_q31: -0.986611
  constraint.torque_q32: -0.991616
  constraint.torque_q41: -0.994965
  constraint.torque_q42: -0.99906
  constraint.normal_force: -0.444019
  constraint.friction+: -0.101668
  constraint.friction-: -0.401777
  constraint.clearance: 6.46872e-07
  constraint.clearance_mid: -0.211617
  constraint.swing_descent: -2.22688
  constraint.impact_friction+: -0.865994
  constraint.impact_friction-: -0.281644
  constraint.liftoff: -0.234118
