format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29513552259836234
  theta_minus: 0.18534339883100309
bezier:
  degree: 5
  coefficients:
    q31: [-1.1088874245007301, -1.7492806642121219, -0.60588339618770115, -0.11281474693113797, 0.13688629435298763, -0.31202576213662753]
    q32: [-0.31202576213662753, -1.0928359922411339, 1.5, -1.4999999999999989, -1.4999985, -1.1088874245007301]
    q41: [0.98775272425194227, 1.2110361800750125, 4.6713867041074664e-19, 0, 1.094366567852556e-17, 0.35498724238246815]
    q42: [0.35498724238246815, 0.86719338238635479, 1.8, 1.7996440202178206, 1.8, 0.98775272425194227]
properties:
  dtheta_plus: 0.31642941187498103
  step_length: 0.34999999999999998
  step_height: 0.10000000000000001
  step_duration: 1.1666944610460364
  speed: 0.29999285304414364
  max_abs_torque: 107.35892717573893
  min_normal_force_mg: 1.2208125955653
  max_friction_ratio: 0.25783616700813222
  swing_clearance_mid: 0.36095428920637879
  cost_of_transport: 1.0847666364899253
  torque_cost: 13462.693699909509
  zero_dynamics_eigenvalue: 0.53516572128084505
  impact_friction_ratio: 0.24482533188727282
  liftoff_velocity: 0.096374523851440269
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 13462.8
  max_constraint_violation: 6.48802e-06
  feasible: true
  evaluations: 3889
  seconds: 0.634637
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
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
  constraint.periodicity: -2.43479e-06
  constraint.eigenvalue: -0.364834
  constraint.phase_velocity: -1.5032
  constraint.torque_q31: -0.78047
  constraint.torque_q32: -0.8985
  constraint.torque_q41: -0.487734
  constraint.torque_q42: -0.984423
  constraint.normal_force: -1.02081
  constraint.friction+: -0.521671
  constraint.friction-: -0.464392
  constraint.torso: 4.15953e-07
  constraint.reach: -0.0490004
  constraint.clearance: -7.28477e-08
  constraint.corner_current_back: -4.76645
  constraint.corner_target_near: -2.13472
  constraint.clearance_mid: -6.21909
  constraint.swing_descent: -25.8656
  constraint.impact_friction+: -0.247855
  constraint.impact_friction-: -0.723459
  constraint.liftoff: -0.207497
  constraint.speed_min: 6.48802e-06
