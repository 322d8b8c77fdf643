format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.49737652341437544
  theta_minus: 0.27464372940574039
bezier:
  degree: 5
  coefficients:
    q31: [-1.2521261918186366, -2.6804882269115478, 0.99676013795457985, -0.9587219208305211, 0.74982329544390791, -0.082325371637346073]
    q32: [-0.082325371637346073, -1.5392579903823176, 1.4999999999932763, -1.5, -1.5, -1.2521261918186366]
    q41: [1.0077745073972313, 1.3085161696015841, 0, 0, 0, 0.21221337267488188]
    q42: [0.21221337267488188, 0.56154294601513532, 1.8, 1.8, 1.8, 1.0077745073972313]
properties:
  dtheta_plus: 0.14857672141212341
  step_length: 0.55000000000000016
  step_height: 0.14999999999999999
  step_duration: 748859.83691236272
  speed: 7.3444985682195868e-07
  max_abs_torque: 44.838638966626547
  min_normal_force_mg: 0.56099549437662666
  max_friction_ratio: 0.41495212984096158
  swing_clearance_mid: 0.24730063444029182
  cost_of_transport: 0.58436648642664613
  torque_cost: 1820087851.5051332
  zero_dynamics_eigenvalue: 0.42646347403658919
  impact_friction_ratio: 0.16150614119636536
  liftoff_velocity: 0.045416625244401994
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.0604e+08
  max_constraint_violation: 8.80897
  feasible: false
  evaluations: 882
  seconds: 0.252905
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
  settings.step_height: 0.15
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
  constraint.periodicity: -0.516941
  constraint.eigenvalue: -0.473537
  constraint.phase_velocity: 8.80897
  constraint.torque_q31: -0.268267
  constraint.torque_q32: -0.940527
  constraint.torque_q41: -0.829507
  constraint.torque_q42: -0.992806
  constraint.normal_force: -0.0180736
  constraint.friction+: -0.139142
  constraint.friction-: 7.73375e-05
  constraint.torso: 0.0558975
  constraint.clearance: 0.0921116
  constraint.corner_current_back: -4.62921
  constraint.corner_target_near: -2.48914
  constraint.clearance_mid: -3.94601
  constraint.swing_descent: -26.2776
  constraint.impact_friction+: -0.334164
  constraint.impact_friction-: -0.653044
  constraint.liftoff: -0.204189
  constraint.speed_min: 0.999994
