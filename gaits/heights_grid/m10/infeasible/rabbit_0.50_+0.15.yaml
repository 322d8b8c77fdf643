format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.45475571908932599
  theta_minus: 0.24803713049457393
bezier:
  degree: 5
  coefficients:
    q31: [-1.3308906328553818, -2.050213293789195, -0.48891049382620955, -0.27796660935969042, 0.23721348436477632, -0.19297036755522873]
    q32: [-0.19297036755522873, -0.87741897661029222, 1.4999999999996882, -1.2499844861675977, -1.499999999999803, -1.3308906328553818]
    q41: [1.0466748577564973, 1.3582789157022477, 4.0645787980818989e-14, 0.43424823809449431, 1.6737801878419588e-13, 0.17642002632399062]
    q42: [0.17642002632399062, 0.42696930427132346, 1.7999999999998921, 1.5913110386331173, 1.8, 1.0466748577564973]
properties:
  dtheta_plus: 0.25230994648590394
  step_length: 0.5
  step_height: 0.14999999999999999
  step_duration: 654768.96545308537
  speed: 7.636281289752505e-07
  max_abs_torque: 67.752412771948713
  min_normal_force_mg: 0.98989567557333347
  max_friction_ratio: 0.30301205100834899
  swing_clearance_mid: 0.30563676692519914
  cost_of_transport: 0.59071408896075639
  torque_cost: 2278586918.6736245
  zero_dynamics_eigenvalue: 0.44149707250617753
  impact_friction_ratio: 0.018530352027241043
  liftoff_velocity: 0.042590624337524037
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 12736.1
  max_constraint_violation: 0.485362
  feasible: false
  evaluations: 2662
  seconds: 0.471924
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.15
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
  constraint.periodicity: -0.485362
  constraint.eigenvalue: -0.458503
  constraint.phase_velocity: -4.88901
  constraint.torque_q31: -0.307031
  constraint.torque_q32: -0.59395
  constraint.torque_q41: -0.158946
  constraint.torque_q42: -0.940672
  constraint.normal_force: -0.488188
  constraint.friction+: -0.0492788
  constraint.friction-: -0.00745523
  constraint.torso: 0.0280237
  constraint.reach: -0.4
  constraint.clearance: 0.0865485
  constraint.corner_current_back: -4.20303
  constraint.corner_target_near: -0.989588
  constraint.clearance_mid: -5.11274
  constraint.swing_descent: -16.9647
  constraint.impact_friction+: -0.481387
  constraint.impact_friction-: -0.518441
  constraint.liftoff: -0.128588
  constraint.speed_min: -0.645099
