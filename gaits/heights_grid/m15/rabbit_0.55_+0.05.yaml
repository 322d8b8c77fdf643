format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4010257020831598
  theta_minus: 0.31648393994119939
bezier:
  degree: 5
  coefficients:
    q31: [-1.0919296219992278, -1.3786209652854231, -0.54204501917677195, 0.45563709439279032, -0.20854116165168224, -0.12758297620622144]
    q32: [-0.12758297620622144, -0.31892744337595286, -0.11168179962827965, -0.71266260750170596, -1.5, -1.0919296219992278]
    q41: [0.53754648933029703, 0.88702035517259226, 9.0530881402539616e-20, 0, 2.0599549897890729e-16, 0.043872481793002703]
    q42: [0.043872481793002703, 0.19623798182396843, 1.8, 1.7999999999998813, 1.4239990234285029, 0.53754648933029703]
properties:
  dtheta_plus: 0.8138570387873415
  step_length: 0.55000000000000004
  step_height: 0.050000000000000003
  step_duration: 1.3308042303703553
  speed: 0.41328392820553189
  max_abs_torque: 70.398532298766924
  min_normal_force_mg: 0.90490940320787017
  max_friction_ratio: 0.49999729092750678
  swing_clearance_mid: 0.21335376266041317
  cost_of_transport: 0.32703450211706525
  torque_cost: 2651.2416561416399
  zero_dynamics_eigenvalue: 0.50392838472267831
  impact_friction_ratio: 0.30479339164648839
  liftoff_velocity: 0.25647379487238253
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2651.23
  max_constraint_violation: 3.41916e-06
  feasible: true
  evaluations: 563
  seconds: 0.11936
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.05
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
  constraint.periodicity: -3.41916e-06
  constraint.eigenvalue: -0.396072
  constraint.phase_velocity: -1.14755
  constraint.torque_q31: -0.779998
  constraint.torque_q32: -0.937497
  constraint.torque_q41: -0.923801
  constraint.torque_q42: -0.988285
  constraint.normal_force: -0.704908
  constraint.friction+: -1.75507e-06
  constraint.friction-: -0.341145
  constraint.torso: -0.16127
  constraint.reach: -0.4
  constraint.clearance: -5.90255e-08
  constraint.corner_current_back: -3.71738
  constraint.corner_target_near: -5.30304e-07
  constraint.clearance_mid: -3.26708
  constraint.swing_descent: -7.66999
  constraint.impact_friction+: -0.769829
  constraint.impact_friction-: -0.186726
  constraint.liftoff: -0.192763
  constraint.speed_min: -0.377656
