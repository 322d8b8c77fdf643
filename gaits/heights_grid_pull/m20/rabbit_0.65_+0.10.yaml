format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.47195591163836004
  theta_minus: 0.42370368814417858
bezier:
  degree: 5
  coefficients:
    q31: [-1.3815973684343921, -2.0473232907304522, -0.579984781261219, 0.22601913027840081, 0.081333994943492041, -0.014423163842344655]
    q32: [-0.014423163842344655, -0.30608493155523903, 1.3284172403744685, -1.5, -1.5, -1.3815973684343921]
    q41: [0.97731715226094629, 1.704178758056818, 0, 0.1445261471010254, 0, 0.034287942641928637]
    q42: [0.034287942641928637, 0.1240014282086076, 1.8, 1.5934770156777833, 1.2426945049307172, 0.97731715226094629]
properties:
  dtheta_plus: 0.81800953095061535
  step_length: 0.65000000000000002
  step_height: 0.10000000000000001
  step_duration: 1.3450404441402271
  speed: 0.48325684393489832
  max_abs_torque: 144.5604988836626
  min_normal_force_mg: 1.0558053305579926
  max_friction_ratio: 0.43914180675940906
  swing_clearance_mid: 0.2426715044409829
  cost_of_transport: 0.71977705698181504
  torque_cost: 9800.9453521537907
  zero_dynamics_eigenvalue: 0.3765705869814524
  impact_friction_ratio: 0.017544140293516929
  liftoff_velocity: 0.062461803621521206
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9800.94
  max_constraint_violation: 4.89023e-06
  feasible: true
  evaluations: 3848
  seconds: 0.632572
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -2.97078e-07
  constraint.eigenvalue: -0.523429
  constraint.phase_velocity: -2.43352
  constraint.torque_q31: -0.585633
  constraint.torque_q32: -0.737134
  constraint.torque_q41: -0.0712111
  constraint.torque_q42: -0.96327
  constraint.normal_force: -0.855805
  constraint.friction+: -0.108579
  constraint.friction-: -0.140955
  constraint.torso: 4.89023e-06
  constraint.contact_pull: -0.313242
  constraint.reach: -0.4
  constraint.clearance: -8.3035e-08
  constraint.corner_current_back: -3.21919
  constraint.corner_target_near: -1.1084
  constraint.clearance_mid: -3.85343
  constraint.swing_descent: -9.14292
  constraint.touchdown_forward: -1.06135e-07
  constraint.impact_friction+: -0.517465
  constraint.impact_friction-: -0.482382
  constraint.liftoff: -0.0495933
  constraint.speed_min: -0.610859
