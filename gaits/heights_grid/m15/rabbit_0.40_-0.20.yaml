format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.092767333501227206
  theta_minus: 0.50112367938166602
bezier:
  degree: 5
  coefficients:
    q31: [-0.023911994210970511, 0.17237268671953701, -0.042204978462655911, 0.33007372809962893, 0.12674254540329441, 0.070671982836543468]
    q32: [0.070671982836543468, -0.096425800624884955, -0.82665698389194242, -0.30641356353727844, -0.28014426710108126, -0.023911994210970511]
    q41: [0.11750418966905567, -0.18261819120498857, 5.2267914023163579e-16, 0.29263318093228746, 0.80566125484919049, 1.1161182613398142]
    q42: [1.1161182613398142, 1.5067030645837427, 1.8, 1.7999999999999998, 1.1044097586502684, 0.11750418966905567]
properties:
  dtheta_plus: 0.61403001859438588
  step_length: 0.39999999999999991
  step_height: -0.20000000000000001
  step_duration: 0.70563861604417644
  speed: 0.56686240081701811
  max_abs_torque: 31.791388987838861
  min_normal_force_mg: 0.19995240963221528
  max_friction_ratio: 0.24943649203916629
  swing_clearance_mid: 0.24275196596716758
  cost_of_transport: 0.37757722218656514
  torque_cost: 333.17121961631943
  zero_dynamics_eigenvalue: 0.2174797958332165
  impact_friction_ratio: 0.15018716304739624
  liftoff_velocity: 0.62661172091059181
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 333.171
  max_constraint_violation: 6.30533e-06
  feasible: true
  evaluations: 885
  seconds: 0.215095
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.2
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
  constraint.periodicity: -2.27935e-06
  constraint.eigenvalue: -0.68252
  constraint.phase_velocity: -4.55336
  constraint.torque_q31: -0.9924
  constraint.torque_q32: -0.990612
  constraint.torque_q41: -0.987678
  constraint.torque_q42: -0.95508
  constraint.normal_force: 6.30533e-06
  constraint.friction+: -0.10516
  constraint.friction-: -0.053367
  constraint.torso: -0.768233
  constraint.clearance: -1.16167e-06
  constraint.corner_previous_front: -0.10911
  constraint.corner_current_front: -3.7116
  constraint.clearance_mid: -3.85504
  constraint.swing_descent: -7.70366
  constraint.impact_friction+: -0.642976
  constraint.impact_friction-: -0.345933
  constraint.liftoff: -0.282492
  constraint.speed_min: -0.889544
