format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10781484894502473
  theta_minus: 0.45375180011941951
bezier:
  degree: 5
  coefficients:
    q31: [-0.070362779246189777, 0.1485753380039179, -0.07840520359166428, 0.20685636945252583, 0.11305186995350176, 0.088971262841963855]
    q32: [0.088971262841963855, -0.027761641611163693, -0.85448931731991418, -0.55606013781698604, -0.35271147723685609, -0.070362779246189777]
    q41: [0.11755339589205097, -0.12164202172908728, 0, 0.19682468864021277, 0.62440578041939088, 0.92201860984463213]
    q42: [0.92201860984463213, 1.3009374830094156, 1.8, 1.8, 1.0164953330895157, 0.11755339589205097]
properties:
  dtheta_plus: 0.76957487912814504
  step_length: 0.40000000000000002
  step_height: -0.14999999999999999
  step_duration: 0.64036602911267837
  speed: 0.62464275401095071
  max_abs_torque: 20.575590485578818
  min_normal_force_mg: 0.19812730987831198
  max_friction_ratio: 0.25355391509742214
  swing_clearance_mid: 0.22542756024690647
  cost_of_transport: 0.28206783819705034
  torque_cost: 205.86868408253699
  zero_dynamics_eigenvalue: 0.27896581840243434
  impact_friction_ratio: 0.16697611956872596
  liftoff_velocity: 0.70409451348630991
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:40Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 205.869
  max_constraint_violation: 2.11468e-06
  feasible: true
  evaluations: 748
  seconds: 0.121165
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.15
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
  constraint.periodicity: 2.58915e-07
  constraint.eigenvalue: -0.621034
  constraint.phase_velocity: -6.23804
  constraint.torque_q31: -0.996719
  constraint.torque_q32: -0.98699
  constraint.torque_q41: -0.98889
  constraint.torque_q42: -0.981184
  constraint.normal_force: 2.11468e-06
  constraint.friction+: -0.0854498
  constraint.friction-: -0.106869
  constraint.torso: -0.839619
  constraint.reach: -0.4
  constraint.clearance: -1.638e-09
  constraint.corner_previous_front: -0.0892337
  constraint.corner_current_front: -3.63309
  constraint.clearance_mid: -3.50855
  constraint.swing_descent: -6.87472
  constraint.impact_friction+: -0.657868
  constraint.impact_friction-: -0.328476
  constraint.liftoff: -0.339476
  constraint.speed_min: -1.08214
