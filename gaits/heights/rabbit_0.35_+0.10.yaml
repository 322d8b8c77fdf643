format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29830041138809488
  theta_minus: 0.17565176093428098
bezier:
  degree: 5
  coefficients:
    q31: [-1.2166035525902033, -1.9848155860062815, -1.1924469516772467, 0.21505278633133368, 0.31252287088143355, -0.36329523997659285]
    q32: [-0.36329523997659285, -1.2987866072186627, 0.58512787179581471, -1.4962483039740677, -1.4710718265352036, -1.2166035525902033]
    q41: [0.92039162609718295, 0.84311199480719567, 0.0059386092410649016, 0.002806297419965824, 4.2818348490871166e-07, 0.16167934551471383]
    q42: [0.16167934551471383, 0.36567132043407552, 1.6182383180841731, 1.6859019476727528, 1.8, 0.92039162609718295]
properties:
  dtheta_plus: 0.3361167949106067
  step_length: 0.35000000000000009
  step_height: 0.10000000000000001
  step_duration: 1.3126955346797731
  speed: 0.26662694490339772
  max_abs_torque: 62.803201485079562
  min_normal_force_mg: 0.80452305991864492
  max_friction_ratio: 0.3052339372295711
  swing_clearance_mid: 0.23469225451650466
  cost_of_transport: 0.76873350635174809
  torque_cost: 5243.4543820015742
  zero_dynamics_eigenvalue: 0.5730077741419507
  impact_friction_ratio: 0.30199815586448014
  liftoff_velocity: 0.17401163783262069
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5242.31
  max_constraint_violation: 7.28185e-06
  feasible: true
  evaluations: 4246
  seconds: 0.691834
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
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
  constraint.periodicity: 7.28185e-06
  constraint.eigenvalue: -0.326992
  constraint.phase_velocity: -1.74158
  constraint.torque_q31: -0.895601
  constraint.torque_q32: -0.905176
  constraint.torque_q41: -0.824703
  constraint.torque_q42: -0.9859
  constraint.normal_force: -0.604524
  constraint.friction+: -0.494489
  constraint.friction-: -0.323513
  constraint.clearance: -0.000366731
  constraint.corner_current_back: -4.04862
  constraint.corner_target_near: -2.98945
  constraint.clearance_mid: -3.69385
  constraint.swing_descent: -27.9031
  constraint.impact_friction+: -0.285277
  constraint.impact_friction-: -0.863481
  constraint.liftoff: -0.429492
