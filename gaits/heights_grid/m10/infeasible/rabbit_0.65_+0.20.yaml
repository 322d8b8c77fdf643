format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.60708998451788465
  theta_minus: 0.34097464138830758
bezier:
  degree: 5
  coefficients:
    q31: [-1.4981649672119211, -2.164719406817412, -0.85370709261147293, 0.2346598239680977, -0.36746153436399681, -0.052260573435702284]
    q32: [-0.052260573435702284, 0.20270500136797359, 0.70181078227668148, -1.4999999999995703, -1.4813755267564079, -1.4981649672119211]
    q41: [1.1479326683375055, 1.5140436173556484, 0.013717888139772646, 1.0515838383066032, 1.5798397116917422, 0.15225313259745255]
    q42: [0.15225313259745255, -1.3532946388126901, 1.7999999999759684, 1.7999999999937868, 1.6847540914814192, 1.1479326683375055]
properties:
  dtheta_plus: 0.45722325353378079
  step_length: 0.65000000000000002
  step_height: 0.20000000000000001
  step_duration: 865899.37024380884
  speed: 7.5066459491358831e-07
  max_abs_torque: 85.034361522430146
  min_normal_force_mg: 0.90053443582285042
  max_friction_ratio: 0.46749187484100996
  swing_clearance_mid: 0.076386776244423915
  cost_of_transport: 0.9074568168657573
  torque_cost: 7869908031.7288761
  zero_dynamics_eigenvalue: 0.48398389775046063
  impact_friction_ratio: 0.12674458843328351
  liftoff_velocity: 0.026431777763132963
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 18926
  max_constraint_violation: 0.416527
  feasible: false
  evaluations: 6419
  seconds: 1.70372
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.2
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
  constraint.periodicity: -0.416527
  constraint.eigenvalue: -0.416016
  constraint.phase_velocity: -0.386681
  constraint.torque_q31: -0.131047
  constraint.torque_q32: -0.736262
  constraint.torque_q41: -0.0826559
  constraint.torque_q42: -0.92904
  constraint.normal_force: -0.0612521
  constraint.friction+: -0.116466
  constraint.friction-: 0.104308
  constraint.torso: -0.00476026
  constraint.clearance: 0.106286
  constraint.corner_current_back: -1.67666
  constraint.corner_target_near: -0.639912
  constraint.clearance_mid: -0.527736
  constraint.swing_descent: -10.6835
  constraint.impact_friction+: -0.62177
  constraint.impact_friction-: -0.370293
  constraint.liftoff: -0.0541629
  constraint.speed_min: -0.412206
