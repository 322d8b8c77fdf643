format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12238209474273019
  theta_minus: 0.70405162643223107
bezier:
  degree: 5
  coefficients:
    q31: [0.0079980972294478592, 0.22920267472823633, 0.33830334841305171, 0.59825953070365634, 0.58700979532051301, 0.66538934068821332]
    q32: [0.66538934068821332, 0.61153267441760595, 0.049642481783096888, -0.26841727638902491, -0.26104991566380564, 0.0079980972294478592]
    q41: [0.14836006485192269, 0.017538231491795592, 0, 2.2223259329976256e-17, 0.31209805424577902, 0.48644502028431436]
    q42: [0.48644502028431436, 0.78904376420656408, 1.8, 1.7999999999999998, 1.2196271687936735, 0.14836006485192269]
properties:
  dtheta_plus: 1.3443486249226715
  step_length: 0.60000000000000031
  step_height: -0.20000000000000001
  step_duration: 0.55109438122250898
  speed: 1.088742728004235
  max_abs_torque: 33.317310663981921
  min_normal_force_mg: 0.19737613322501785
  max_friction_ratio: 0.45789812320051532
  swing_clearance_mid: 0.25761265659525301
  cost_of_transport: 0.18280716565795352
  torque_cost: 132.6320922352258
  zero_dynamics_eigenvalue: 0.30458766105301188
  impact_friction_ratio: 0.27542682421046877
  liftoff_velocity: 0.78009870475181997
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 132.632
  max_constraint_violation: 7.23657e-06
  feasible: true
  evaluations: 546
  seconds: 0.0869397
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -7.23657e-06
  constraint.eigenvalue: -0.595412
  constraint.phase_velocity: -30.1523
  constraint.torque_q31: -0.996355
  constraint.torque_q32: -0.996355
  constraint.torque_q41: -0.993309
  constraint.torque_q42: -0.950665
  constraint.normal_force: 4.06557e-06
  constraint.friction+: -0.040073
  constraint.friction-: -0.156538
  constraint.clearance: -3.18017e-07
  constraint.corner_previous_front: -0.0587401
  constraint.corner_current_front: -3.66519
  constraint.clearance_mid: -4.15225
  constraint.swing_descent: -5.13519
  constraint.impact_friction+: -0.843999
  constraint.impact_friction-: -0.312921
  constraint.liftoff: -0.274518
