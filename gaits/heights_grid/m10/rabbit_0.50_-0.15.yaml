format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13621256361965034
  theta_minus: 0.54839786579595873
bezier:
  degree: 5
  coefficients:
    q31: [-0.098481011050337242, 0.11713435894852342, 0.044848596849791734, 0.33683015575002112, 0.26794027187464031, 0.29829460821014964]
    q32: [0.29829460821014964, 0.19502939970569017, -0.4885605995303971, -0.53466826150142677, -0.39899631054010204, -0.098481011050337242]
    q41: [0.12693038217277583, -0.063482041160816294, 0, 0.027876781276999153, 0.44679610007779724, 0.70260000248302024]
    q42: [0.70260000248302024, 1.0696192157852258, 1.8, 1.8, 1.1095658771509689, 0.12693038217277583]
properties:
  dtheta_plus: 1.0196987835823683
  step_length: 0.50000000000000011
  step_height: -0.14999999999999999
  step_duration: 0.60946222356032431
  speed: 0.82039539231673209
  max_abs_torque: 26.94150026570631
  min_normal_force_mg: 0.1938784914806401
  max_friction_ratio: 0.38204712718493572
  swing_clearance_mid: 0.23502145074145839
  cost_of_transport: 0.20615704246985311
  torque_cost: 141.77607485310759
  zero_dynamics_eigenvalue: 0.30802658222659207
  impact_friction_ratio: 0.22765805975704689
  liftoff_velocity: 0.74942188038283231
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 141.776
  max_constraint_violation: 6.26999e-06
  feasible: true
  evaluations: 749
  seconds: 0.190864
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -6.26999e-06
  constraint.eigenvalue: -0.591973
  constraint.phase_velocity: -13.8907
  constraint.torque_q31: -0.997416
  constraint.torque_q32: -0.991891
  constraint.torque_q41: -0.978755
  constraint.torque_q42: -0.96774
  constraint.normal_force: 3.91393e-06
  constraint.friction+: -0.0493317
  constraint.friction-: -0.129162
  constraint.torso: -0.831339
  constraint.clearance: -4.64716e-08
  constraint.corner_previous_front: -0.0922049
  constraint.corner_current_front: -3.57857
  constraint.clearance_mid: -3.70043
  constraint.swing_descent: -5.23443
  constraint.impact_friction+: -0.709504
  constraint.impact_friction-: -0.265547
  constraint.liftoff: -0.314215
  constraint.speed_min: -1.73466
