format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30443486179197488
  theta_minus: 0.21573935004765618
bezier:
  degree: 5
  coefficients:
    q31: [-0.91112413029002526, -0.92802471685806343, -0.44071989783316695, 0.31404771580389856, -0.1816201004727957, -0.16431783631170377]
    q32: [-0.16431783631170377, -0.359000084107297, -0.39126359439473346, -1.0413683922150743, -1.5, -0.91112413029002526]
    q41: [0.59730235069722726, 0.53426196238474832, 2.5342870613621529e-16, 2.2536545094333169e-14, 3.0267725179812622e-16, 0.14403818641984642]
    q42: [0.14403818641984642, 0.39642679012116377, 1.7999999999999821, 1.7999999999999183, 1.7999999999999923, 0.59730235069722726]
properties:
  dtheta_plus: 0.6803514781365827
  step_length: 0.40000000000000013
  step_height: 0.050000000000000003
  step_duration: 1.1756456739124868
  speed: 0.34023856751738918
  max_abs_torque: 48.631799483292916
  min_normal_force_mg: 0.75990193224490499
  max_friction_ratio: 0.40641453707261338
  swing_clearance_mid: 0.21480210395766286
  cost_of_transport: 0.35460342801828504
  torque_cost: 1740.64487644068
  zero_dynamics_eigenvalue: 0.55687545250467663
  impact_friction_ratio: 0.16706199603612484
  liftoff_velocity: 0.34241920272144377
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1740.64
  max_constraint_violation: 2.62668e-06
  feasible: true
  evaluations: 1431
  seconds: 0.233293
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.05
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
  constraint.periodicity: -2.62668e-06
  constraint.eigenvalue: -0.343125
  constraint.phase_velocity: -0.909058
  constraint.torque_q31: -0.896099
  constraint.torque_q32: -0.938111
  constraint.torque_q41: -0.912228
  constraint.torque_q42: -0.968551
  constraint.normal_force: -0.559901
  constraint.friction+: -0.071115
  constraint.friction-: -0.404227
  constraint.torso: -0.402962
  constraint.reach: -0.4
  constraint.clearance: -1.1581e-09
  constraint.corner_current_back: -4.21569
  constraint.corner_target_near: -0.299898
  constraint.clearance_mid: -3.29604
  constraint.swing_descent: -14.127
  constraint.impact_friction+: -0.657944
  constraint.impact_friction-: -0.328387
  constraint.liftoff: -0.334558
  constraint.speed_min: -0.13415
