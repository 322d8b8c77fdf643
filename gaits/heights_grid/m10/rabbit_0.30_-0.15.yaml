format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.076950135294673414
  theta_minus: 0.35363595081195592
bezier:
  degree: 5
  coefficients:
    q31: [-0.0081662005059430498, 0.16538874572440238, -0.041621194380638951, 0.20494024672944033, 0.048699745157539921, -0.053821951065648049]
    q32: [-0.053821951065648049, -0.225580143380291, -0.87478977277717651, -0.36175679894284446, -0.21130071540723414, -0.0081662005059430498]
    q41: [0.11377676528602083, -0.12809943804454565, 9.26442286059391e-23, 0.25037865239554868, 0.72406297150629639, 1.0662604386186896]
    q42: [1.0662604386186896, 1.4783975809283063, 1.8, 1.5030303357859933, 0.87769045384594324, 0.11377676528602083]
properties:
  dtheta_plus: 0.53912800026235996
  step_length: 0.30000000000000016
  step_height: -0.14999999999999999
  step_duration: 0.63774151710753157
  speed: 0.47041002028634782
  max_abs_torque: 20.416421357887302
  min_normal_force_mg: 0.19938030286513503
  max_friction_ratio: 0.20947851778104448
  swing_clearance_mid: 0.19957868964332343
  cost_of_transport: 0.34096379163902119
  torque_cost: 246.15530422952935
  zero_dynamics_eigenvalue: 0.2687770215884982
  impact_friction_ratio: 0.13123547629338805
  liftoff_velocity: 0.66079635038198092
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, height -0.15 m, degree 5, started from rabbit_0.30_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 246.155
  max_constraint_violation: 5.25133e-06
  feasible: true
  evaluations: 5983
  seconds: 0.972735
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.15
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
  constraint.periodicity: -1.17511e-06
  constraint.eigenvalue: -0.631223
  constraint.phase_velocity: -2.93336
  constraint.torque_q31: -0.994187
  constraint.torque_q32: -0.993455
  constraint.torque_q41: -0.988727
  constraint.torque_q42: -0.981474
  constraint.normal_force: 5.25133e-06
  constraint.friction+: -0.0979022
  constraint.friction-: -0.0717496
  constraint.torso: -0.782161
  constraint.reach: -0.4
  constraint.clearance: -8.96236e-07
  constraint.corner_previous_front: -0.186396
  constraint.corner_current_front: -2.70672
  constraint.clearance_mid: -2.99157
  constraint.swing_descent: -9.82579
  constraint.impact_friction+: -0.625869
  constraint.impact_friction-: -0.365629
  constraint.liftoff: -0.418753
  constraint.speed_min: -0.568035
