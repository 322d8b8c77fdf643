format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24846342501770058
  theta_minus: 0.1426428552493037
bezier:
  degree: 5
  coefficients:
    q31: [-0.87546806051905124, -0.79343312681568146, -0.41744548963905165, 0.05951989177558395, -0.25504071731920702, -0.27938044318637856]
    q32: [-0.27938044318637856, -0.47016706860718938, -0.74185957360121724, -1.3734704940423021, -1.4890281641956864, -0.87546806051905124]
    q41: [0.63250112212323839, 0.45748500754808441, 9.7405228860829011e-16, 0, 1.5138458330048493e-17, 0.22253844799190162]
    q42: [0.22253844799190162, 0.55283211051751302, 1.8, 1.8, 1.7999999999999996, 0.63250112212323839]
properties:
  dtheta_plus: 0.58922705500415506
  step_length: 0.29999999999999993
  step_height: 0.050000000000000003
  step_duration: 0.95825722495945675
  speed: 0.31306834134508377
  max_abs_torque: 41.041126964061249
  min_normal_force_mg: 0.4566558313158236
  max_friction_ratio: 0.50001872987667839
  swing_clearance_mid: 0.2182015464075302
  cost_of_transport: 0.46497824603158933
  torque_cost: 1544.5566808726142
  zero_dynamics_eigenvalue: 0.54201396221309106
  impact_friction_ratio: 0.070032993232629556
  liftoff_velocity: 0.4279557913907831
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.3 m, height 0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1544.56
  max_constraint_violation: 8.26814e-06
  feasible: true
  evaluations: 1515
  seconds: 0.365785
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.05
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
  constraint.periodicity: 7.01307e-07
  constraint.eigenvalue: -0.357986
  constraint.phase_velocity: -1.26816
  constraint.torque_q31: -0.931311
  constraint.torque_q32: -0.925139
  constraint.torque_q41: -0.944795
  constraint.torque_q42: -0.943586
  constraint.normal_force: -0.256656
  constraint.friction+: 8.26814e-06
  constraint.friction-: -0.44166
  constraint.torso: -0.438039
  constraint.clearance: 7.94377e-07
  constraint.corner_current_back: -3.93819
  constraint.corner_target_near: -0.851733
  constraint.clearance_mid: -3.36403
  constraint.swing_descent: -19.883
  constraint.impact_friction+: -0.56864
  constraint.impact_friction-: -0.428916
  constraint.liftoff: -0.488832
  constraint.speed_min: -0.0435582
