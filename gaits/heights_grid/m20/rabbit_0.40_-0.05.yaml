format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1661203669700439
  theta_minus: 0.34869987452985285
bezier:
  degree: 5
  coefficients:
    q31: [-0.19326437761961887, 0.028014621451202232, 0.083987488756804743, 0.0080138192349668864, 0.17595439358059584, 0.19110494698967961]
    q32: [0.19110494698967961, 0.061667489605315623, -0.13649867493811177, -0.95823506524511837, -0.53878784528035739, -0.19326437761961887]
    q41: [0.13460779945344131, -0.064911401320611961, 2.9116757561866574e-21, 0, 0.10215542848550685, 0.39550963323463778]
    q42: [0.39550963323463778, 0.85790606297053884, 1.1868280012527079, 1.8, 0.99965701906050475, 0.13460779945344131]
properties:
  dtheta_plus: 0.94475419083875622
  step_length: 0.39999999999999991
  step_height: -0.050000000000000003
  step_duration: 0.63305231956921304
  speed: 0.63185930709834004
  max_abs_torque: 15.120530498504662
  min_normal_force_mg: 0.2000003105499506
  max_friction_ratio: 0.45512173747487761
  swing_clearance_mid: 0.16167085361389799
  cost_of_transport: 0.15696893791295172
  torque_cost: 87.408325267252707
  zero_dynamics_eigenvalue: 0.47581236031849505
  impact_friction_ratio: 0.24629209448340261
  liftoff_velocity: 0.6912422080736399
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 87.4083
  max_constraint_violation: 7.3388e-07
  feasible: true
  evaluations: 6494
  seconds: 1.0259
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.05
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
  constraint.periodicity: 4.09222e-07
  constraint.eigenvalue: -0.424188
  constraint.phase_velocity: -7.5284
  constraint.torque_q31: -0.998776
  constraint.torque_q32: -0.989839
  constraint.torque_q41: -0.998844
  constraint.torque_q42: -0.993841
  constraint.normal_force: -6.98948e-07
  constraint.friction+: -0.00897574
  constraint.friction-: -0.191025
  constraint.torso: -0.925153
  constraint.reach: -0.4
  constraint.clearance: 7.3388e-07
  constraint.corner_previous_front: -0.27517
  constraint.corner_current_front: -2.49866
  constraint.clearance_mid: -2.23342
  constraint.swing_descent: -4.1436
  constraint.impact_friction+: -0.724637
  constraint.impact_friction-: -0.246346
  constraint.liftoff: -0.416594
  constraint.speed_min: -1.1062
