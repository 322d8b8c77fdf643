format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14215751138933166
  theta_minus: 0.30992103254721143
bezier:
  degree: 5
  coefficients:
    q31: [-0.16439848485411743, 0.050379685340070424, 0.085544840078543613, 0.055811139017228971, 0.1410485161329858, 0.11844312607594396]
    q32: [0.11844312607594396, -0.0014990069762505498, -0.3982062995014683, -0.8625193284836955, -0.45250186148906446, -0.16439848485411743]
    q41: [0.14313710812936101, -0.068606394416179467, 1.0205847041907861e-18, 0, 0.17812225138081714, 0.48161097414232446]
    q42: [0.48161097414232446, 0.90401126012921817, 1.8, 1.8, 0.90554239059772801, 0.14313710812936101]
properties:
  dtheta_plus: 0.87823458749884953
  step_length: 0.34999999999999998
  step_height: -0.050000000000000003
  step_duration: 0.58943905570859489
  speed: 0.59378488176228339
  max_abs_torque: 14.149557031503672
  min_normal_force_mg: 0.19999353868891678
  max_friction_ratio: 0.42696553168804458
  swing_clearance_mid: 0.20962554602308969
  cost_of_transport: 0.13972841087875565
  torque_cost: 62.26170048491506
  zero_dynamics_eigenvalue: 0.47509265602828515
  impact_friction_ratio: 0.23605989520772694
  liftoff_velocity: 0.69774386853142722
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 62.2615
  max_constraint_violation: 9.87111e-06
  feasible: true
  evaluations: 867
  seconds: 0.139777
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -4.71113e-06
  constraint.eigenvalue: -0.424907
  constraint.phase_velocity: -6.99404
  constraint.torque_q31: -0.999398
  constraint.torque_q32: -0.991102
  constraint.torque_q41: -0.998978
  constraint.torque_q42: -0.99658
  constraint.normal_force: 9.87111e-06
  constraint.friction+: -0.0146057
  constraint.friction-: -0.185384
  constraint.torso: -0.909894
  constraint.reach: -0.4
  constraint.clearance: -3.19102e-07
  constraint.corner_previous_front: -0.531349
  constraint.corner_current_front: -2.88223
  constraint.clearance_mid: -3.19251
  constraint.swing_descent: -5.15817
  constraint.impact_friction+: -0.716371
  constraint.impact_friction-: -0.25688
  constraint.liftoff: -0.466816
  constraint.speed_min: -0.979294
