format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.081831053140594925
  theta_minus: 0.44585182882437452
bezier:
  degree: 5
  coefficients:
    q31: [-0.0022938351988244787, 0.18395834643399833, -0.00019558883502123766, 0.31705591266536565, 0.074082559016474911, -0.011688865391645598]
    q32: [-0.011688865391645598, -0.18977525476865215, -0.7661604855732419, -0.26698259965268184, -0.22627599961965189, -0.0022938351988244787]
    q41: [0.12572080151767362, -0.19497578930202236, 6.6525430625376965e-14, 0.33837838321710811, 0.87648149949349541, 1.1998766258332547]
    q42: [1.1998766258332547, 1.5918525158244778, 1.8, 1.8, 1.040039233331064, 0.12572080151767362]
properties:
  dtheta_plus: 0.51489230318945389
  step_length: 0.34999999999999998
  step_height: -0.20000000000000001
  step_duration: 0.72613272252902583
  speed: 0.48200554683859376
  max_abs_torque: 27.218423890568225
  min_normal_force_mg: 0.19887725261740655
  max_friction_ratio: 0.22415554617780506
  swing_clearance_mid: 0.24477992353962114
  cost_of_transport: 0.40913334030534387
  torque_cost: 351.80768043731695
  zero_dynamics_eigenvalue: 0.20716804381126416
  impact_friction_ratio: 0.14008473559272533
  liftoff_velocity: 0.59794374724109778
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 351.807
  max_constraint_violation: 6.08239e-06
  feasible: true
  evaluations: 2053
  seconds: 0.370721
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -2.38687e-06
  constraint.eigenvalue: -0.692832
  constraint.phase_velocity: -2.98548
  constraint.torque_q31: -0.993241
  constraint.torque_q32: -0.991758
  constraint.torque_q41: -0.98729
  constraint.torque_q42: -0.967074
  constraint.normal_force: 6.08239e-06
  constraint.friction+: -0.106315
  constraint.friction-: -0.0609202
  constraint.torso: -0.728892
  constraint.reach: -0.4
  constraint.clearance: -1.07884e-06
  constraint.corner_previous_front: -0.182363
  constraint.corner_current_front: -3.27357
  constraint.clearance_mid: -3.8956
  constraint.swing_descent: -9.00199
  constraint.impact_friction+: -0.633895
  constraint.impact_friction-: -0.356435
  constraint.liftoff: -0.300351
  constraint.speed_min: -0.606688
