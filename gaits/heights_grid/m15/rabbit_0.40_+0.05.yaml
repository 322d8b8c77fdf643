format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30745676369367836
  theta_minus: 0.21237612519377311
bezier:
  degree: 5
  coefficients:
    q31: [-0.90428251229147194, -0.94490496251410749, -0.39193273287747621, 0.28892737720985634, -0.18386636468865361, -0.16308515504590274]
    q32: [-0.16308515504590274, -0.37254464997989123, -0.20889841694390202, -1.0504512243461199, -1.4999999999999967, -0.90428251229147194]
    q41: [0.58561854702264371, 0.54361491130555017, 1.8743695907967923e-17, 7.671161923709775e-19, 0, 0.14288961030640801]
    q42: [0.14288961030640801, 0.40250803541331642, 1.7999999999999636, 1.7999999999999559, 1.7999999999999996, 0.58561854702264371]
properties:
  dtheta_plus: 0.6502413659082702
  step_length: 0.39999999999999991
  step_height: 0.050000000000000003
  step_duration: 1.2232105752859288
  speed: 0.32700829119834812
  max_abs_torque: 55.572703435451579
  min_normal_force_mg: 0.91660504076783089
  max_friction_ratio: 0.3541724302122668
  swing_clearance_mid: 0.21855796982576725
  cost_of_transport: 0.38676260435098653
  torque_cost: 2253.7707113879378
  zero_dynamics_eigenvalue: 0.57876594729832809
  impact_friction_ratio: 0.17248547129225297
  liftoff_velocity: 0.31536475708455602
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2253.77
  max_constraint_violation: 2.59729e-06
  feasible: true
  evaluations: 1753
  seconds: 0.274381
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
  constraint.periodicity: -2.59729e-06
  constraint.eigenvalue: -0.321234
  constraint.phase_velocity: -0.542806
  constraint.torque_q31: -0.864397
  constraint.torque_q32: -0.938472
  constraint.torque_q41: -0.889137
  constraint.torque_q42: -0.971842
  constraint.normal_force: -0.716604
  constraint.friction+: -0.133665
  constraint.friction-: -0.446417
  constraint.torso: -0.409043
  constraint.reach: -0.4
  constraint.clearance: 1.22639e-09
  constraint.corner_current_back: -4.2814
  constraint.corner_target_near: -0.278328
  constraint.clearance_mid: -3.37116
  constraint.swing_descent: -13.9251
  constraint.impact_friction+: -0.6627
  constraint.impact_friction-: -0.322749
  constraint.liftoff: -0.31424
  constraint.speed_min: -0.090051
