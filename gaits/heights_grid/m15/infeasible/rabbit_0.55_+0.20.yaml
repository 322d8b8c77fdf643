format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.54279900540419035
  theta_minus: 0.26651049300083085
bezier:
  degree: 5
  coefficients:
    q31: [-1.3438810568105415, -2.5505224224452654, -0.54268940054207548, -0.69468126737606462, 0.65980965912988143, -0.063356571563885272]
    q32: [-0.063356571563885272, -1.1938507025956506, 1.4999999999969953, -1.5, -1.5, -1.3438810568105415]
    q41: [1.2000012, 1.6693769153666471, 0, 1.7999999999802101, 0, 0.25757122631672985]
    q42: [0.25757122631672985, 0.63117526557415204, 1.7999999999975964, 1.7999999999988465, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.090289183938219483
  step_length: 0.54999999999999993
  step_height: 0.20000000000000001
  step_duration: 801216.66929394577
  speed: 6.8645601255984241e-07
  max_abs_torque: 93.774735763098164
  min_normal_force_mg: 0.99499214932877733
  max_friction_ratio: 0.45431425291248018
  swing_clearance_mid: 0.20771820692444146
  cost_of_transport: 1.0143477081113232
  torque_cost: 8457841115.5195389
  zero_dynamics_eigenvalue: 0.39761229030841572
  impact_friction_ratio: 0.15494512315822162
  liftoff_velocity: 0.012645700993574125
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 24307.2
  max_constraint_violation: 0.588542
  feasible: false
  evaluations: 1024
  seconds: 0.186351
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.2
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
  constraint.periodicity: -0.588542
  constraint.eigenvalue: -0.502388
  constraint.phase_velocity: 0.0622378
  constraint.torque_q31: 0.212341
  constraint.torque_q32: -0.577078
  constraint.torque_q41: -0.283886
  constraint.torque_q42: -0.978853
  constraint.normal_force: -0.604527
  constraint.friction+: -0.0945005
  constraint.friction-: 0.011536
  constraint.torso: 0.10335
  constraint.reach: 2.23052e-07
  constraint.clearance: 0.135177
  constraint.corner_current_back: -3.59688
  constraint.corner_target_near: -2.57413
  constraint.clearance_mid: -3.15436
  constraint.swing_descent: -21.9497
  constraint.impact_friction+: -0.340986
  constraint.impact_friction-: -0.647222
  constraint.liftoff: -0.0991761
  constraint.speed_min: -0.137938
