format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10897369347692037
  theta_minus: 0.4530690320854221
bezier:
  degree: 5
  coefficients:
    q31: [-0.066445862706788331, 0.15253896803912759, 0.018185820870582382, 0.23388476814264048, 0.12774267076715029, 0.1014371156858737]
    q32: [0.1014371156858737, 0.0040449658628159413, -0.66373996450026651, -0.51172028023578908, -0.32248761949309557, -0.066445862706788331]
    q41: [0.1390798709868952, -0.10090943011747602, 4.2511789529305283e-19, 0.21882088547428705, 0.63969709952910014, 0.92739936532625622]
    q42: [0.92739936532625622, 1.2668127390202901, 1.8, 1.8, 0.99161317563261364, 0.1390798709868952]
properties:
  dtheta_plus: 0.7979359713437788
  step_length: 0.40000000000000008
  step_height: -0.14999999999999999
  step_duration: 0.62680887737771074
  speed: 0.63815305500046837
  max_abs_torque: 17.946416416438339
  min_normal_force_mg: 0.19779445162346168
  max_friction_ratio: 0.24990705076889519
  swing_clearance_mid: 0.22766232625663935
  cost_of_transport: 0.24727283309648312
  torque_cost: 169.45283028635669
  zero_dynamics_eigenvalue: 0.27952463195964045
  impact_friction_ratio: 0.18847032589794388
  liftoff_velocity: 0.69448600150151829
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 169.453
  max_constraint_violation: 1.51744e-06
  feasible: true
  evaluations: 733
  seconds: 0.178851
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: 3.27933e-07
  constraint.eigenvalue: -0.620475
  constraint.phase_velocity: -7.37649
  constraint.torque_q31: -0.997361
  constraint.torque_q32: -0.990289
  constraint.torque_q41: -0.990224
  constraint.torque_q42: -0.985686
  constraint.normal_force: 1.51744e-06
  constraint.friction+: -0.0771958
  constraint.friction-: -0.113966
  constraint.torso: -0.81322
  constraint.clearance: -1.39288e-09
  constraint.corner_previous_front: -0.116904
  constraint.corner_current_front: -3.41001
  constraint.clearance_mid: -3.55325
  constraint.swing_descent: -6.99036
  constraint.impact_friction+: -0.676559
  constraint.impact_friction-: -0.30614
  constraint.liftoff: -0.334938
  constraint.speed_min: -1.12718
