format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10523375007602048
  theta_minus: 0.55284755551738318
bezier:
  degree: 5
  coefficients:
    q31: [-0.038572704232650412, 0.18429965076958393, 0.070992400168707587, 0.33852764128780838, 0.19687122154366343, 0.18007039887391837]
    q32: [0.18007039887391837, 0.071646520917286377, -0.59195095969926959, -0.33533294408322234, -0.30450322354638598, -0.038572704232650412]
    q41: [0.14541688699767885, -0.14769541809799869, 4.3372006908343066e-17, 0.3136689053166829, 0.75194306790634957, 1.0242932919713486]
    q42: [1.0242932919713486, 1.3342680246130267, 1.8, 1.8, 1.1377687405387573, 0.14541688699767885]
properties:
  dtheta_plus: 0.78027936581885671
  step_length: 0.45000000000000007
  step_height: -0.20000000000000001
  step_duration: 0.66432367272777415
  speed: 0.67738064812933529
  max_abs_torque: 32.423855429481264
  min_normal_force_mg: 0.1991048221160106
  max_friction_ratio: 0.27176651798394807
  swing_clearance_mid: 0.24141128446174795
  cost_of_transport: 0.29860862774765773
  torque_cost: 248.53062483421391
  zero_dynamics_eigenvalue: 0.23076240930186492
  impact_friction_ratio: 0.1883859474021603
  liftoff_velocity: 0.64330707247642582
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 248.531
  max_constraint_violation: 2.47688e-06
  feasible: true
  evaluations: 614
  seconds: 0.100447
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.2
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
  constraint.periodicity: 6.50529e-07
  constraint.eigenvalue: -0.669238
  constraint.phase_velocity: -8.34817
  constraint.torque_q31: -0.994478
  constraint.torque_q32: -0.99436
  constraint.torque_q41: -0.990361
  constraint.torque_q42: -0.953275
  constraint.normal_force: 2.47688e-06
  constraint.friction+: -0.090208
  constraint.friction-: -0.091868
  constraint.torso: -0.753963
  constraint.reach: -0.4
  constraint.clearance: 3.28694e-07
  constraint.corner_previous_front: -0.06755
  constraint.corner_current_front: -3.69281
  constraint.clearance_mid: -3.82823
  constraint.swing_descent: -6.90442
  constraint.impact_friction+: -0.676487
  constraint.impact_friction-: -0.306228
  constraint.liftoff: -0.262736
  constraint.speed_min: -1.25793
