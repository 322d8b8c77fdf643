format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.083888805452978818
  theta_minus: 0.3466631540696517
bezier:
  degree: 5
  coefficients:
    q31: [-0.03670134870065242, 0.16697912041403115, -0.039138473591167795, 0.19352966929792076, 0.00039316649428359915, -0.077834805809007979]
    q32: [-0.077834805809007979, -0.20174435530487261, -0.84824562882762522, -0.44143354098056986, -0.2620226719747849, -0.03670134870065242]
    q41: [0.1367541429887684, -0.1263987025224326, 0, 0.27286204141437453, 0.76192814641789819, 1.0801249762507406]
    q42: [1.0801249762507406, 1.4389438595222301, 1.8, 1.7318513284602579, 0.89215395534211794, 0.1367541429887684]
properties:
  dtheta_plus: 0.57133016135257864
  step_length: 0.29999999999999993
  step_height: -0.14999999999999999
  step_duration: 0.64743746238296263
  speed: 0.46336521661230096
  max_abs_torque: 13.237254245732856
  min_normal_force_mg: 0.19953948835539956
  max_friction_ratio: 0.19848355086764119
  swing_clearance_mid: 0.2189531209273553
  cost_of_transport: 0.32236164240404191
  torque_cost: 214.70802484917044
  zero_dynamics_eigenvalue: 0.25962350834087711
  impact_friction_ratio: 0.13970634109990254
  liftoff_velocity: 0.6537918664247937
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.3 m, height -0.15 m, degree 5, started from rabbit_0.30_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 214.708
  max_constraint_violation: 4.71757e-06
  feasible: true
  evaluations: 5984
  seconds: 1.38838
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -4.07179e-07
  constraint.eigenvalue: -0.640376
  constraint.phase_velocity: -2.98089
  constraint.torque_q31: -0.997472
  constraint.torque_q32: -0.993733
  constraint.torque_q41: -0.99402
  constraint.torque_q42: -0.992225
  constraint.normal_force: 4.71757e-06
  constraint.friction+: -0.0897759
  constraint.friction-: -0.104286
  constraint.torso: -0.803157
  constraint.clearance: -8.84834e-07
  constraint.corner_previous_front: -0.190009
  constraint.corner_current_front: -2.96049
  constraint.clearance_mid: -3.37906
  constraint.swing_descent: -9.72562
  constraint.impact_friction+: -0.633553
  constraint.impact_friction-: -0.356828
  constraint.liftoff: -0.397057
  constraint.speed_min: -0.544551
