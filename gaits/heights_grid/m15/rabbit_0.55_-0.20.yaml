format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12946521474002537
  theta_minus: 0.64677670869953219
bezier:
  degree: 5
  coefficients:
    q31: [-0.088117091311084639, 0.14745953332763159, -0.018510948430843371, 0.32247784176409527, 0.30174776865463621, 0.36469541721772958]
    q32: [0.36469541721772958, 0.26874296821777194, -0.65458540133053145, -0.48982804961751647, -0.43513632034457905, -0.088117091311084639]
    q41: [0.12197861926156986, -0.10440949667122121, 0, 0.18310396099827236, 0.54052928045016368, 0.76883744908305651]
    q42: [0.76883744908305651, 1.1027983068782767, 1.8, 1.8, 1.2627586790779679, 0.12197861926156986]
properties:
  dtheta_plus: 1.027809821715348
  step_length: 0.55000000000000004
  step_height: -0.20000000000000001
  step_duration: 0.62880344621685491
  speed: 0.87467714006504027
  max_abs_torque: 39.759332002428536
  min_normal_force_mg: 0.19912996613081188
  max_friction_ratio: 0.33873042442016393
  swing_clearance_mid: 0.23641150929271953
  cost_of_transport: 0.26839619060498421
  torque_cost: 218.95665650366001
  zero_dynamics_eigenvalue: 0.25895288457597565
  impact_friction_ratio: 0.20580366256716279
  liftoff_velocity: 0.71426328145136597
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 218.956
  max_constraint_violation: 7.12984e-06
  feasible: true
  evaluations: 631
  seconds: 0.105802
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.2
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
  constraint.periodicity: -7.12984e-06
  constraint.eigenvalue: -0.641047
  constraint.phase_velocity: -14.5447
  constraint.torque_q31: -0.994487
  constraint.torque_q32: -0.985026
  constraint.torque_q41: -0.991247
  constraint.torque_q42: -0.929742
  constraint.normal_force: 5.00333e-06
  constraint.friction+: -0.0724814
  constraint.friction-: -0.106908
  constraint.torso: -0.829438
  constraint.clearance: -3.7935e-08
  constraint.corner_previous_front: -0.00249538
  constraint.corner_current_front: -3.93373
  constraint.clearance_mid: -3.72823
  constraint.swing_descent: -5.37769
  constraint.impact_friction+: -0.691315
  constraint.impact_friction-: -0.288157
  constraint.liftoff: -0.257373
  constraint.speed_min: -1.9156
