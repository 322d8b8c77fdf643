format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.091177464616287285
  theta_minus: 0.40565646207744466
bezier:
  degree: 5
  coefficients:
    q31: [-0.046625277553136821, 0.15336954698619482, -0.10534274914773931, 0.19674065793192674, 0.06284423021226708, 0.004181101147802388]
    q32: [0.004181101147802388, -0.13964255672928017, -0.93602308987281946, -0.51858542255306883, -0.30695312063281249, -0.046625277553136821]
    q41: [0.10517932942978146, -0.13466841992769268, 2.3159353159422916e-18, 0.21525205356335811, 0.67644071164816155, 0.99723442541536678]
    q42: [0.99723442541536678, 1.4023629412596739, 1.8, 1.8, 0.9663444221845171, 0.10517932942978146]
properties:
  dtheta_plus: 0.65116954632230428
  step_length: 0.34999999999999992
  step_height: -0.14999999999999999
  step_duration: 0.64074082956087408
  speed: 0.54624269884575527
  max_abs_torque: 16.842023879559296
  min_normal_force_mg: 0.19950570492014305
  max_friction_ratio: 0.22788911076411084
  swing_clearance_mid: 0.22631523345233487
  cost_of_transport: 0.33379094771519308
  torque_cost: 246.564289651812
  zero_dynamics_eigenvalue: 0.27415451615358699
  impact_friction_ratio: 0.13838633102506492
  liftoff_velocity: 0.68868868369570602
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 246.564
  max_constraint_violation: 6.18581e-06
  feasible: true
  evaluations: 714
  seconds: 0.115738
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -1.37777e-06
  constraint.eigenvalue: -0.625845
  constraint.phase_velocity: -4.2264
  constraint.torque_q31: -0.996196
  constraint.torque_q32: -0.991459
  constraint.torque_q41: -0.991493
  constraint.torque_q42: -0.987393
  constraint.normal_force: 6.18581e-06
  constraint.friction+: -0.092725
  constraint.friction-: -0.0820436
  constraint.torso: -0.838097
  constraint.reach: -0.4
  constraint.clearance: -1.0339e-06
  constraint.corner_previous_front: -0.125443
  constraint.corner_current_front: -3.52548
  constraint.clearance_mid: -3.5263
  constraint.swing_descent: -7.99783
  constraint.impact_friction+: -0.63236
  constraint.impact_friction-: -0.3582
  constraint.liftoff: -0.370676
  constraint.speed_min: -0.820811
