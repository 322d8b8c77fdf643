format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33081899187033714
  theta_minus: 0.21327170519351943
bezier:
  degree: 5
  coefficients:
    q31: [-1.0148614808994787, -1.8629156484393847, -0.43858721913444293, 0.1801807154695329, 0.5629306514487169, -0.13048556093187091]
    q32: [-0.13048556093187091, -1.1898111054513876, -0.031297694401852323, -1.5, -1.499818052529676, -1.0148614808994787]
    q41: [0.93398623061842945, 0.90248332799134467, 6.7762635780344027e-20, 0.5130730455131377, 1.6940658945086007e-20, 0.25341578481092714]
    q42: [0.25341578481092714, 0.5847442219855794, 1.8, 0.8239231505079917, 1.8, 0.93398623061842945]
properties:
  dtheta_plus: 0.35891449694814059
  step_length: 0.39999999999999986
  step_height: 0.10000000000000001
  step_duration: 1.3301704729088693
  speed: 0.30071333573152026
  max_abs_torque: 50.318380402544278
  min_normal_force_mg: 0.76460912704582018
  max_friction_ratio: 0.21284093430355228
  swing_clearance_mid: 0.15064342232239319
  cost_of_transport: 0.64044192390954946
  torque_cost: 4526.6345493692288
  zero_dynamics_eigenvalue: 0.53772056776232124
  impact_friction_ratio: 0.33818190318575853
  liftoff_velocity: 0.19871019329980194
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4524.21
  max_constraint_violation: 9.80254e-06
  feasible: true
  evaluations: 6029
  seconds: 1.44423
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.1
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
  constraint.periodicity: -9.80254e-06
  constraint.eigenvalue: -0.362279
  constraint.phase_velocity: -2.22056
  constraint.torque_q31: -0.887468
  constraint.torque_q32: -0.977047
  constraint.torque_q41: -0.908569
  constraint.torque_q42: -0.996493
  constraint.normal_force: -0.564608
  constraint.friction+: -0.403459
  constraint.friction-: -0.304165
  constraint.torso: 5.43006e-06
  constraint.clearance: -2.34405e-06
  constraint.corner_current_back: -2.0129
  constraint.corner_target_near: -3.01964
  constraint.clearance_mid: -2.01287
  constraint.swing_descent: -30.8964
  constraint.impact_friction+: -0.15329
  constraint.impact_friction-: -0.794007
  constraint.liftoff: -0.415972
  constraint.speed_min: -0.00347329
