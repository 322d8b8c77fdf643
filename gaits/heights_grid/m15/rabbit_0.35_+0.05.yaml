format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27842261842521915
  theta_minus: 0.17699193731974627
bezier:
  degree: 5
  coefficients:
    q31: [-0.85749268026864911, -0.85965142681652629, -0.37251583616144329, 0.22852762918447128, -0.18565730666581692, -0.19355912109944778]
    q32: [-0.19355912109944778, -0.42187320050508637, -0.35190419889092861, -1.3498884734120165, -1.5, -0.85749268026864911]
    q41: [0.60808917771771076, 0.51135575479628104, 0, 8.2942911445107342e-16, 0, 0.19105117086923895]
    q42: [0.19105117086923895, 0.51046619666609327, 1.8, 1.8, 1.8, 0.60808917771771076]
properties:
  dtheta_plus: 0.58192623237700447
  step_length: 0.34999999999999998
  step_height: 0.050000000000000003
  step_duration: 1.1419458494511536
  speed: 0.30649439302942283
  max_abs_torque: 53.441309147592804
  min_normal_force_mg: 0.82693180308864511
  max_friction_ratio: 0.36484255244252434
  swing_clearance_mid: 0.21576320478475836
  cost_of_transport: 0.45718747849645991
  torque_cost: 2444.5401363297387
  zero_dynamics_eigenvalue: 0.58306063771446337
  impact_friction_ratio: 0.08613321536443283
  liftoff_velocity: 0.33527913523357777
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2444.54
  max_constraint_violation: 2.81145e-06
  feasible: true
  evaluations: 1030
  seconds: 0.167537
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -2.81145e-06
  constraint.eigenvalue: -0.316939
  constraint.phase_velocity: -0.629912
  constraint.torque_q31: -0.875128
  constraint.torque_q32: -0.950479
  constraint.torque_q41: -0.884763
  constraint.torque_q42: -0.961599
  constraint.normal_force: -0.62693
  constraint.friction+: -0.111765
  constraint.friction-: -0.486942
  constraint.torso: -0.467852
  constraint.reach: -0.4
  constraint.clearance: 1.64135e-10
  constraint.corner_current_back: -4.0868
  constraint.corner_target_near: -1.01867
  constraint.clearance_mid: -3.31526
  constraint.swing_descent: -17.4091
  constraint.impact_friction+: -0.583971
  constraint.impact_friction-: -0.41234
  constraint.liftoff: -0.369388
  constraint.speed_min: -0.0216674
