format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14868896920610616
  theta_minus: 0.59401817734878981
bezier:
  degree: 5
  coefficients:
    q31: [-0.11206251277222315, 0.1065127225819498, 0.15436240998602796, 0.35742133936547005, 0.37359610564779966, 0.43166432864941134]
    q32: [0.43166432864941134, 0.33233550952651081, -0.22304748013083342, -0.55476683240144953, -0.41494849258718042, -0.11206251277222315]
    q41: [0.13809755095445844, -0.028079160174070888, 4.7087779147728234e-17, 0, 0.30786960963054, 0.53605816122098138]
    q42: [0.53605816122098138, 0.91244478212813052, 1.8, 1.8, 1.1492121069607941, 0.13809755095445844]
properties:
  dtheta_plus: 1.1731547878884829
  step_length: 0.55000000000000004
  step_height: -0.14999999999999999
  step_duration: 0.59003373443689733
  speed: 0.93215009227378542
  max_abs_torque: 27.614954203038437
  min_normal_force_mg: 0.19626836555027122
  max_friction_ratio: 0.41647570737650624
  swing_clearance_mid: 0.24082033150240656
  cost_of_transport: 0.17179289269288386
  torque_cost: 106.0767552753528
  zero_dynamics_eigenvalue: 0.32181529416204613
  impact_friction_ratio: 0.26770806236966072
  liftoff_velocity: 0.78302774614584814
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 106.076
  max_constraint_violation: 9.06596e-06
  feasible: true
  evaluations: 528
  seconds: 0.173476
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.speed_min: 0.3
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
  constraint.periodicity: -9.06596e-06
  constraint.eigenvalue: -0.578185
  constraint.phase_velocity: -19.886
  constraint.torque_q31: -0.997524
  constraint.torque_q32: -0.996815
  constraint.torque_q41: -0.99685
  constraint.torque_q42: -0.966107
  constraint.normal_force: 5.48443e-06
  constraint.friction+: -0.021106
  constraint.friction-: -0.145501
  constraint.torso: -0.823875
  constraint.clearance: -4.62353e-07
  constraint.corner_previous_front: -0.121368
  constraint.corner_current_front: -3.54803
  constraint.clearance_mid: -3.81641
  constraint.swing_descent: -4.72292
  constraint.impact_friction+: -0.741594
  constraint.impact_friction-: -0.22439
  constraint.liftoff: -0.312021
  constraint.speed_min: -2.10719
