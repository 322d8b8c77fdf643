format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.65882782230134462
  theta_minus: 0.26192649369199428
bezier:
  degree: 5
  coefficients:
    q31: [-1.4430605237569032, -2.0954248621995171, -1.0834752186644896, 0.13402711483798824, -0.44745038766806938, -0.11923212339645034]
    q32: [-0.11923212339645034, 0.20061355199130032, 0.34689989486963185, -1.5, -1.5, -1.4430605237569032]
    q41: [0.88107640186303871, 1.5977665857644823, 1.8618958284866149e-10, 0, 0.8763011372795354, 0.074928233128810778]
    q42: [0.074928233128810778, -1.0704543405070037, 1.7999999999541569, 1.8, 1.3184057764144415, 0.88107640186303871]
properties:
  dtheta_plus: 0
  step_length: 0.65000000000000002
  step_height: 0.20000000000000001
  step_duration: 920754.31599333568
  speed: 7.0594293038828898e-07
  max_abs_torque: 87.299707582405091
  min_normal_force_mg: 1.1593081197570201
  max_friction_ratio: 0.44270355450690674
  swing_clearance_mid: 0.13940618824354353
  cost_of_transport: 0.59180834305413754
  torque_cost: 4117759597.6896834
  zero_dynamics_eigenvalue: 0.42440697706356734
  impact_friction_ratio: 0.44785492322131848
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7.14676e+08
  max_constraint_violation: 10.9823
  feasible: false
  evaluations: 582
  seconds: 0.113072
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -0.749418
  constraint.eigenvalue: -0.475593
  constraint.phase_velocity: 10.9823
  constraint.torque_q31: 0.0228042
  constraint.torque_q32: -0.782774
  constraint.torque_q41: -0.228397
  constraint.torque_q42: -0.921895
  constraint.normal_force: -0.877595
  constraint.friction+: -0.313847
  constraint.friction-: 0.335265
  constraint.torso: 2.03392e-05
  constraint.clearance: 0.208247
  constraint.corner_current_back: -2.9649
  constraint.corner_target_near: 0.00662066
  constraint.clearance_mid: -1.78812
  constraint.swing_descent: -5.92609
  constraint.impact_friction+: -0.865062
  constraint.impact_friction-: -0.0475903
  constraint.liftoff: -0.0550276
  constraint.speed_min: 0.999993
