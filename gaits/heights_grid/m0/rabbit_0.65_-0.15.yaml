format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20406979756589738
  theta_minus: 0.65885639517027939
bezier:
  degree: 5
  coefficients:
    q31: [-0.25440952166652009, -0.057822679210189715, 0.18514044856134296, 0.28616126707192047, 0.47705893399452254, 0.61552193195321259]
    q32: [0.61552193195321259, 0.48620659458633431, 0.027683619468299215, -0.65629980054868431, -0.59285177452425097, -0.25440952166652009]
    q41: [0.16295947151744361, 0.036424440764443566, 5.3690844493767779e-16, 8.0767310877129826e-16, 0.014220088986616974, 0.14894894975033182]
    q42: [0.14894894975033182, 0.563681868683238, 1.7999999999999996, 1.7999999999999994, 1.2632668387038084, 0.16295947151744361]
properties:
  dtheta_plus: 1.3083563853747118
  step_length: 0.65000000000000002
  step_height: -0.14999999999999999
  step_duration: 0.64560439166726191
  speed: 1.0068085167781875
  max_abs_torque: 25.041149636027917
  min_normal_force_mg: 0.20000732011532815
  max_friction_ratio: 0.50004629503195175
  swing_clearance_mid: 0.24781169326495384
  cost_of_transport: 0.14670322615170109
  torque_cost: 97.600738728010214
  zero_dynamics_eigenvalue: 0.32833903662576913
  impact_friction_ratio: 0.35681847039902792
  liftoff_velocity: 0.75036420187429131
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 97.6008
  max_constraint_violation: 9.3692e-06
  feasible: true
  evaluations: 579
  seconds: 0.0937344
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: 1.40707e-06
  constraint.eigenvalue: -0.571661
  constraint.phase_velocity: -23.0463
  constraint.torque_q31: -0.993003
  constraint.torque_q32: -0.995872
  constraint.torque_q41: -0.999254
  constraint.torque_q42: -0.972131
  constraint.normal_force: -7.59202e-06
  constraint.friction+: 9.3692e-06
  constraint.friction-: -0.200017
  constraint.torso: -0.9481
  constraint.reach: -0.4
  constraint.clearance: 7.35249e-07
  constraint.corner_previous_front: -0.210973
  constraint.corner_current_front: -3.54408
  constraint.clearance_mid: -3.95623
  constraint.swing_descent: -3.80691
  constraint.impact_friction+: -0.806985
  constraint.impact_friction-: -0.134854
  constraint.liftoff: -0.283597
  constraint.speed_min: -2.35602
