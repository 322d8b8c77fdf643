format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30081024926690453
  theta_minus: 0.21973625917032338
bezier:
  degree: 5
  coefficients:
    q31: [-0.92867543181421364, -0.92103326919675133, -0.49811131309242612, 0.332981065981307, -0.18831251329259918, -0.17479509677864474]
    q32: [-0.17479509677864474, -0.35227277184150796, -0.57184870952273348, -0.98992087195998602, -1.5, -0.92867543181421364]
    q41: [0.61061160849255003, 0.52740251455675757, 3.2467481157207828e-16, 7.339055053376441e-17, 9.7248130501072916e-17, 0.14394395529586804]
    q42: [0.14394395529586804, 0.38668154491050188, 1.8, 1.7999999999999998, 1.8, 0.61061160849255003]
properties:
  dtheta_plus: 0.71772742686270419
  step_length: 0.39999999999999997
  step_height: 0.050000000000000003
  step_duration: 1.1248122049277429
  speed: 0.35561491798152711
  max_abs_torque: 41.948894567696541
  min_normal_force_mg: 0.60329028746337743
  max_friction_ratio: 0.48053532467749605
  swing_clearance_mid: 0.21310059326380526
  cost_of_transport: 0.3239605467195148
  torque_cost: 1306.605527382947
  zero_dynamics_eigenvalue: 0.53072648068496608
  impact_friction_ratio: 0.17016070788692003
  liftoff_velocity: 0.37338751167127332
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1306.6
  max_constraint_violation: 2.7269e-06
  feasible: true
  evaluations: 1328
  seconds: 0.365782
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.7269e-06
  constraint.eigenvalue: -0.369274
  constraint.phase_velocity: -1.32892
  constraint.torque_q31: -0.921794
  constraint.torque_q32: -0.931669
  constraint.torque_q41: -0.933672
  constraint.torque_q42: -0.96595
  constraint.normal_force: -0.403289
  constraint.friction+: -0.011742
  constraint.friction-: -0.363026
  constraint.torso: -0.380423
  constraint.clearance: -7.01386e-09
  constraint.corner_current_back: -4.15997
  constraint.corner_target_near: -0.269385
  constraint.clearance_mid: -3.26201
  constraint.swing_descent: -14.1435
  constraint.impact_friction+: -0.660664
  constraint.impact_friction-: -0.325165
  constraint.liftoff: -0.355936
  constraint.speed_min: -0.185403
