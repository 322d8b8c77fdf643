format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14223656524275502
  theta_minus: 0.30998288489505105
bezier:
  degree: 5
  coefficients:
    q31: [-0.16031680631488451, 0.053361894652678377, 0.10085369889744268, 0.085282674579081244, 0.15329611799517609, 0.12547031100445458]
    q32: [0.12547031100445458, 0.010861657730722687, -0.37405254949100342, -0.82267008547758391, -0.43122712473568037, -0.16031680631488451]
    q41: [0.15129001650697202, -0.060402600017538055, 0, 0, 0.18259950710538078, 0.484154682143906]
    q42: [0.484154682143906, 0.8931337705500243, 1.8, 1.8, 0.88889453038748023, 0.15129001650697202]
properties:
  dtheta_plus: 0.88479017709940655
  step_length: 0.34999999999999998
  step_height: -0.050000000000000003
  step_duration: 0.58677634656136879
  speed: 0.59647939466386579
  max_abs_torque: 12.761568721563993
  min_normal_force_mg: 0.19999439380906353
  max_friction_ratio: 0.47236610033971715
  swing_clearance_mid: 0.20943703096764504
  cost_of_transport: 0.12782437718756426
  torque_cost: 55.434440439764096
  zero_dynamics_eigenvalue: 0.47176529303421361
  impact_friction_ratio: 0.25159230643264247
  liftoff_velocity: 0.69539783980918402
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 55.4342
  max_constraint_violation: 8.67608e-06
  feasible: true
  evaluations: 986
  seconds: 0.15736
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.05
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
  constraint.periodicity: -5.0733e-06
  constraint.eigenvalue: -0.428235
  constraint.phase_velocity: -7.20866
  constraint.torque_q31: -0.999455
  constraint.torque_q32: -0.992762
  constraint.torque_q41: -0.99912
  constraint.torque_q42: -0.997095
  constraint.normal_force: 8.67608e-06
  constraint.friction+: -0.00552598
  constraint.friction-: -0.194465
  constraint.torso: -0.895183
  constraint.reach: -0.4
  constraint.clearance: -3.51581e-07
  constraint.corner_previous_front: -0.550669
  constraint.corner_current_front: -2.82776
  constraint.clearance_mid: -3.18874
  constraint.swing_descent: -5.2239
  constraint.impact_friction+: -0.728878
  constraint.impact_friction-: -0.2409
  constraint.liftoff: -0.469787
  constraint.speed_min: -0.988277
