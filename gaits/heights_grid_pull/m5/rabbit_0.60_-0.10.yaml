format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29537758870279296
  theta_minus: 0.50421840176514576
bezier:
  degree: 5
  coefficients:
    q31: [-0.12188790503344379, -0.15466386480506028, -0.17700428592687492, 0.74941958259318031, 0.29368628086310977, 0.36719683557827432]
    q32: [0.36719683557827432, 0.32211534926824403, -0.72589677502221939, -0.59128566035329377, -0.17985733699121415, -0.12188790503344379]
    q41: [0.014895050612445428, 0.03039129374579929, 5.4939403991861174e-16, 3.2430803984729093e-12, 0.6054737679427411, 0.63591755032488673]
    q42: [0.63591755032488673, 0.57985446896082049, 1.7999999999852379, 1.7999999999704714, 0, 0.014895050612445428]
properties:
  dtheta_plus: 0.95341435534143937
  step_length: 0.60000000000000009
  step_height: -0.10000000000000001
  step_duration: 1.4542150090686026
  speed: 0.41259373356646128
  max_abs_torque: 58.283112625011114
  min_normal_force_mg: 0.92435480883071919
  max_friction_ratio: 0.49372399440545384
  swing_clearance_mid: 0.14388844792364397
  cost_of_transport: 0.19943453577354087
  torque_cost: 1703.9743230091622
  zero_dynamics_eigenvalue: 0.53563209481474683
  impact_friction_ratio: 0.27543018454224333
  liftoff_velocity: 0.42994339992353769
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, height -0.1 m, degree 5, started from rabbit_0.60_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1703.98
  max_constraint_violation: 5.37918e-06
  feasible: true
  evaluations: 1004
  seconds: 0.248177
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: 4.14587e-07
  constraint.eigenvalue: -0.364368
  constraint.phase_velocity: -0.240623
  constraint.torque_q31: -0.909471
  constraint.torque_q32: -0.976672
  constraint.torque_q41: -0.850993
  constraint.torque_q42: -0.977172
  constraint.normal_force: -0.724411
  constraint.friction+: -0.00726786
  constraint.friction-: -0.358024
  constraint.torso: -0.543848
  constraint.contact_pull: 5.37918e-06
  constraint.reach: -0.4
  constraint.clearance: -0.025545
  constraint.corner_previous_front: -9.51836e-08
  constraint.corner_current_front: -2.51173
  constraint.clearance_mid: -1.87777
  constraint.swing_descent: -4.86626
  constraint.touchdown_forward: -3.68276e-09
  constraint.impact_friction+: -0.747592
  constraint.impact_friction-: -0.216508
  constraint.liftoff: -0.256782
  constraint.speed_min: -0.375303
