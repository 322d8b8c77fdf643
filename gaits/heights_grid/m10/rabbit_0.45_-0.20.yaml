format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10589612117275357
  theta_minus: 0.55191642680382025
bezier:
  degree: 5
  coefficients:
    q31: [-0.04632037812099829, 0.17404095719334747, 0.0043926337262143716, 0.32764114162115077, 0.18269169043453506, 0.16517111743771873]
    q32: [0.16517111743771873, 0.038405898386023096, -0.7165681313210398, -0.35736175824096039, -0.32557621932784186, -0.04632037812099829]
    q41: [0.13177507554444645, -0.16215914275004473, 0, 0.28902049027040344, 0.74370777114430653, 1.0244171803801603]
    q42: [1.0244171803801603, 1.3659071539039844, 1.8, 1.8, 1.1500864555132728, 0.13177507554444645]
properties:
  dtheta_plus: 0.75284560049228555
  step_length: 0.45000000000000001
  step_height: -0.20000000000000001
  step_duration: 0.67739528752073574
  speed: 0.66430931583093578
  max_abs_torque: 33.761421396623973
  min_normal_force_mg: 0.19907671808389546
  max_friction_ratio: 0.27300221104190509
  swing_clearance_mid: 0.24011663240323644
  cost_of_transport: 0.31729333982229674
  torque_cost: 269.7746816292165
  zero_dynamics_eigenvalue: 0.22865254729328252
  impact_friction_ratio: 0.17689360863681305
  liftoff_velocity: 0.6474957901534425
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 269.775
  max_constraint_violation: 2.48018e-06
  feasible: true
  evaluations: 598
  seconds: 0.0977543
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
  constraint.periodicity: 5.24124e-07
  constraint.eigenvalue: -0.671347
  constraint.phase_velocity: -7.4029
  constraint.torque_q31: -0.993787
  constraint.torque_q32: -0.993089
  constraint.torque_q41: -0.989674
  constraint.torque_q42: -0.949341
  constraint.normal_force: 2.48018e-06
  constraint.friction+: -0.0942077
  constraint.friction-: -0.0752376
  constraint.torso: -0.782486
  constraint.reach: -0.4
  constraint.clearance: 3.29765e-07
  constraint.corner_previous_front: -0.0611508
  constraint.corner_current_front: -3.81474
  constraint.clearance_mid: -3.80233
  constraint.swing_descent: -6.82661
  constraint.impact_friction+: -0.666545
  constraint.impact_friction-: -0.318167
  constraint.liftoff: -0.265482
  constraint.speed_min: -1.21436
