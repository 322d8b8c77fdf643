format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18901781338998655
  theta_minus: 0.38818695826260052
bezier:
  degree: 5
  coefficients:
    q31: [-0.20724942724495601, 0.031892098969704658, 0.081548038481967178, 0.039965081979915273, 0.2549829688520302, 0.30631542120011601]
    q32: [0.30631542120011601, 0.19874150243856559, -0.27096993727521229, -0.92317412973597668, -0.58967193382367855, -0.20724942724495601]
    q41: [0.14219233420247596, -0.06311032839014924, 3.7872871318601748e-17, 0, 0.0063359990795820546, 0.26947218061750605]
    q42: [0.26947218061750605, 0.71193027111131446, 1.8, 1.8, 1.1059086479534839, 0.14219233420247596]
properties:
  dtheta_plus: 1.0742240436074872
  step_length: 0.45000000000000007
  step_height: -0.050000000000000003
  step_duration: 0.64439154590804737
  speed: 0.6983331840052005
  max_abs_torque: 16.751733226798923
  min_normal_force_mg: 0.29356698128210246
  max_friction_ratio: 0.50002764720539306
  swing_clearance_mid: 0.21541249662320308
  cost_of_transport: 0.15098848115147265
  torque_cost: 77.104403491667995
  zero_dynamics_eigenvalue: 0.49691022596587348
  impact_friction_ratio: 0.28380030364653314
  liftoff_velocity: 0.67772335570466347
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 77.1044
  max_constraint_violation: 8.04545e-06
  feasible: true
  evaluations: 682
  seconds: 0.114263
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: 4.55116e-07
  constraint.eigenvalue: -0.40309
  constraint.phase_velocity: -9.42717
  constraint.torque_q31: -0.996919
  constraint.torque_q32: -0.997382
  constraint.torque_q41: -0.999173
  constraint.torque_q42: -0.987528
  constraint.normal_force: -0.0935674
  constraint.friction+: 8.04545e-06
  constraint.friction-: -0.293575
  constraint.torso: -0.904185
  constraint.clearance: 8.33475e-07
  constraint.corner_previous_front: -0.470112
  constraint.corner_current_front: -3.20508
  constraint.clearance_mid: -3.30825
  constraint.swing_descent: -3.29646
  constraint.impact_friction+: -0.754023
  constraint.impact_friction-: -0.207986
  constraint.liftoff: -0.376861
  constraint.speed_min: -1.32778
