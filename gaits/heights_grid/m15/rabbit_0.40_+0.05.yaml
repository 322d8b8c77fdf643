format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30745912242773193
  theta_minus: 0.21237273598037051
bezier:
  degree: 5
  coefficients:
    q31: [-0.90438934970071649, -0.9449712634671853, -0.39186517690679057, 0.28848227182140013, -0.18401554660448613, -0.16318387341641746]
    q32: [-0.16318387341641746, -0.37254889504583166, -0.20826301371272937, -1.0500472842196267, -1.4999999999999969, -0.90438934970071649]
    q41: [0.58559873140044905, 0.54363008783103206, 1.9163951025039098e-19, 0, 0, 0.14285149564805597]
    q42: [0.14285149564805597, 0.4024034007746955, 1.7999999999996128, 1.7999999999995644, 1.8, 0.58559873140044905]
properties:
  dtheta_plus: 0.65032828058318459
  step_length: 0.39999999999999991
  step_height: 0.050000000000000003
  step_duration: 1.2229974005200388
  speed: 0.32706529043308946
  max_abs_torque: 55.572799810217781
  min_normal_force_mg: 0.91672753336098611
  max_friction_ratio: 0.35396602538810251
  swing_clearance_mid: 0.21859832013162656
  cost_of_transport: 0.38678549045889288
  torque_cost: 2253.7700271774652
  zero_dynamics_eigenvalue: 0.57878960032808846
  impact_friction_ratio: 0.1726319569987789
  liftoff_velocity: 0.31536193294236853
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2253.77
  max_constraint_violation: 2.6101e-06
  feasible: true
  evaluations: 1736
  seconds: 0.279608
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.6101e-06
  constraint.eigenvalue: -0.32121
  constraint.phase_velocity: -0.543391
  constraint.torque_q31: -0.86439
  constraint.torque_q32: -0.938365
  constraint.torque_q41: -0.889047
  constraint.torque_q42: -0.971869
  constraint.normal_force: -0.716726
  constraint.friction+: -0.133873
  constraint.friction-: -0.44633
  constraint.torso: -0.40891
  constraint.reach: -0.4
  constraint.clearance: 1.26885e-09
  constraint.corner_current_back: -4.28203
  constraint.corner_target_near: -0.277439
  constraint.clearance_mid: -3.37197
  constraint.swing_descent: -13.9214
  constraint.impact_friction+: -0.662828
  constraint.impact_friction-: -0.322596
  constraint.liftoff: -0.31421
  constraint.speed_min: -0.0902411
