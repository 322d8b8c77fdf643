format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18901904281481963
  theta_minus: 0.38818583251488847
bezier:
  degree: 5
  coefficients:
    q31: [-0.207250310550775, 0.031907697702290183, 0.081564266075799349, 0.039959865574435018, 0.25497547512964036, 0.30630839720276026]
    q32: [0.30630839720276026, 0.19873206863801079, -0.27095658499930131, -0.92318708804654226, -0.58968082904437014, -0.207250310550775]
    q41: [0.14218779892050623, -0.063139321884058408, 1.3668994186316272e-18, 1.6787299659518675e-17, 0.0063378815414669842, 0.26948013407285204]
    q42: [0.26948013407285204, 0.71195054288642501, 1.8, 1.7999999999999998, 1.1058890406348123, 0.14218779892050623]
properties:
  dtheta_plus: 1.0742089635217495
  step_length: 0.45000000000000007
  step_height: -0.050000000000000003
  step_duration: 0.64441436714215861
  speed: 0.6983084532948185
  max_abs_torque: 16.749133805603403
  min_normal_force_mg: 0.29349185747580786
  max_friction_ratio: 0.50002765626694512
  swing_clearance_mid: 0.21541152158780993
  cost_of_transport: 0.15098268644328777
  torque_cost: 77.104404597011055
  zero_dynamics_eigenvalue: 0.49689882085083059
  impact_friction_ratio: 0.28379399847266978
  liftoff_velocity: 0.67772905406513217
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 77.1044
  max_constraint_violation: 8.04648e-06
  feasible: true
  evaluations: 901
  seconds: 0.145376
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: 4.5223e-07
  constraint.eigenvalue: -0.403101
  constraint.phase_velocity: -9.42612
  constraint.torque_q31: -0.996919
  constraint.torque_q32: -0.997386
  constraint.torque_q41: -0.999173
  constraint.torque_q42: -0.987532
  constraint.normal_force: -0.0934923
  constraint.friction+: 8.04648e-06
  constraint.friction-: -0.2935
  constraint.torso: -0.904184
  constraint.reach: -0.4
  constraint.clearance: 8.32462e-07
  constraint.corner_previous_front: -0.470108
  constraint.corner_current_front: -3.20508
  constraint.clearance_mid: -3.30823
  constraint.swing_descent: -3.29654
  constraint.impact_friction+: -0.754018
  constraint.impact_friction-: -0.207992
  constraint.liftoff: -0.376866
  constraint.speed_min: -1.32769
