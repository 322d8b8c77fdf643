format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1974947195430547
  theta_minus: 0.27502112110171439
bezier:
  degree: 5
  coefficients:
    q31: [-0.18385984033124236, -0.34257082190635768, -0.098816167731388488, 0.33113749875182896, -0.07245491900360361, -0.16436038931211633]
    q32: [-0.16436038931211633, -0.43021667954696041, -0.65305805682022255, -0.59067496567823197, -0.23426684395007671, -0.18385984033124236]
    q41: [0.046587586677100279, 0.10585303910340678, 8.8137071995009136e-17, 0.15839615232972115, 0.7061825456311952, 0.95262036592838639]
    q42: [0.95262036592838639, 1.202795334342865, 1.1634157505289306, 1.0232876735585916, 1.3639889108544654e-15, 0.046587586677100279]
properties:
  dtheta_plus: 0.4422172528975552
  step_length: 0.34999999999999998
  step_height: -0.10000000000000001
  step_duration: 1.1666608649642436
  speed: 0.30000149187375624
  max_abs_torque: 58.978087710832973
  min_normal_force_mg: 0.99816421575842429
  max_friction_ratio: 0.32837462799640893
  swing_clearance_mid: 0.079850692377646693
  cost_of_transport: 0.43362154427121158
  torque_cost: 2964.0641616269604
  zero_dynamics_eigenvalue: 0.53035995325354524
  impact_friction_ratio: 0.12173601109656262
  liftoff_velocity: 0.34831368716046601
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, height -0.1 m, degree 5, started from rabbit_0.35_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2964.06
  max_constraint_violation: 1.2049e-06
  feasible: true
  evaluations: 5718
  seconds: 1.43619
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: 2.27165e-07
  constraint.eigenvalue: -0.36964
  constraint.phase_velocity: -0.665383
  constraint.torque_q31: -0.962766
  constraint.torque_q32: -0.990231
  constraint.torque_q41: -0.84672
  constraint.torque_q42: -0.994029
  constraint.normal_force: -0.800082
  constraint.friction+: -0.189412
  constraint.friction-: -0.507048
  constraint.torso: -0.791046
  constraint.contact_pull: 5.54547e-07
  constraint.reach: -1.12575e-05
  constraint.clearance: 1.2049e-06
  constraint.corner_previous_front: 1.73983e-07
  constraint.corner_current_front: -1.51155
  constraint.clearance_mid: -0.597014
  constraint.swing_descent: -7.76169
  constraint.touchdown_forward: -5.82533
  constraint.impact_friction+: -0.61718
  constraint.impact_friction-: -0.375492
  constraint.liftoff: -0.346133
  constraint.speed_min: -3.47566e-06
