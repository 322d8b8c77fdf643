format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.51801983544606223
  theta_minus: -0.034806826715641503
bezier:
  degree: 5
  coefficients:
    q31: [-1.2622843725187169, -1.9984033472184239, -0.53685457870525843, 0.052935497338951372, 0.090331932552592614, -0.43416895083826934]
    q32: [-0.43416895083826934, -1.316889478689822, -0.17653727423580393, -1.0653908154575091, -1.4999999999999944, -1.2622843725187169]
    q41: [1.2000012, 1.6187246448169597, 0, 0, 0, 0.51019637409994589]
    q42: [0.51019637409994589, 1.2833819787341865, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999988
  step_height: 0.20000000000000001
  step_duration: 483213.00873041915
  speed: 6.2084421275869993e-07
  max_abs_torque: 93.403401426235803
  min_normal_force_mg: -0.079400884438670161
  max_friction_ratio: 56.477246341750202
  swing_clearance_mid: 0.22091134158258574
  cost_of_transport: 1.4852112227565699
  torque_cost: 5821936400.0227518
  zero_dynamics_eigenvalue: 0.41648699060109662
  impact_friction_ratio: 0.071805964053750809
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.3 m, height 0.2 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5.07317e+09
  max_constraint_violation: 180.886
  feasible: false
  evaluations: 316
  seconds: 0.107597
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
  settings.step_height: 0.2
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
  constraint.periodicity: -2.04142
  constraint.eigenvalue: -0.483513
  constraint.phase_velocity: 180.886
  constraint.torque_q31: -0.612625
  constraint.torque_q32: -0.86727
  constraint.torque_q41: -0.613398
  constraint.torque_q42: -0.991461
  constraint.normal_force: 0.279401
  constraint.friction+: -0.0684847
  constraint.friction-: 0.262266
  constraint.torso: -0.350735
  constraint.clearance: 0.258464
  constraint.corner_current_back: -5.03036
  constraint.corner_target_near: -1.3824
  constraint.clearance_mid: -3.41823
  constraint.swing_descent: -26.5147
  constraint.impact_friction+: -0.427094
  constraint.impact_friction-: -0.570337
  constraint.liftoff: -0.157233
  constraint.speed_min: 0.999998
