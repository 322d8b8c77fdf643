format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3509938095507853
  theta_minus: 0.25764397489092189
bezier:
  degree: 5
  coefficients:
    q31: [-1.1147109948953924, -1.6900636032180896, -0.80758299501782915, 0.31768296815312985, 0.22795832662927035, -0.089658404830637972]
    q32: [-0.089658404830637972, -0.6587209559259577, 1.4707869697072125, -1.3604982456969483, -1.5, -1.1147109948953924]
    q41: [0.92185140527176901, 1.0981362591472141, 7.9197580568277082e-19, 0, 0, 0.089021794025674533]
    q42: [0.089021794025674533, 0.23744957638624001, 1.8, 0.094769995947097577, 1.8, 0.92185140527176901]
properties:
  dtheta_plus: 0.47741872552772902
  step_length: 0.44999999999999968
  step_height: 0.10000000000000001
  step_duration: 1.4680932571598531
  speed: 0.30652003733779259
  max_abs_torque: 113.78728921875151
  min_normal_force_mg: 1.2953645587186244
  max_friction_ratio: 0.35114671571315964
  swing_clearance_mid: 0.13881281190764055
  cost_of_transport: 0.67985164279294519
  torque_cost: 9090.3329795043992
  zero_dynamics_eigenvalue: 0.55166227782662725
  impact_friction_ratio: 0.13305951672614258
  liftoff_velocity: 0.10324985244054402
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9090.32
  max_constraint_violation: 8.64603e-06
  feasible: true
  evaluations: 4556
  seconds: 0.776017
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.1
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
  constraint.periodicity: -8.64603e-06
  constraint.eigenvalue: -0.348338
  constraint.phase_velocity: -0.575661
  constraint.torque_q31: -0.781093
  constraint.torque_q32: -0.780474
  constraint.torque_q41: -0.424544
  constraint.torque_q42: -0.969626
  constraint.normal_force: -1.09536
  constraint.friction+: -0.379391
  constraint.friction-: -0.294613
  constraint.torso: 1.66872e-06
  constraint.clearance: -1.37383e-07
  constraint.corner_current_back: -1.57284
  constraint.corner_target_near: -1.75633
  constraint.clearance_mid: -1.77626
  constraint.swing_descent: -20.1167
  constraint.impact_friction+: -0.363735
  constraint.impact_friction-: -0.627529
  constraint.liftoff: -0.165676
  constraint.speed_min: -0.0219928
