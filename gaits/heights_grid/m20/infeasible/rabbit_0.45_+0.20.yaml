format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58304114573628663
  theta_minus: 0.070019676479075199
bezier:
  degree: 5
  coefficients:
    q31: [-1.345519787551722, -2.2655454863344344, -0.67456911678181786, 0.27978389890176514, 0.26624407235613412, -0.26606050534896969]
    q32: [-0.26606050534896969, -1.1599284317253507, 1.4999999998893279, -1.4999999965580477, -1.4999999999460061, -1.345519787551722]
    q41: [0.92612441307688731, 1.129547670127788, 0, 0, 0, 0.0733274931021064]
    q42: [0.0733274931021064, 0.20933689515997358, 1.8, 1.8, 1.8, 0.92612441307688731]
properties:
  dtheta_plus: 0
  step_length: 0.45000000000000001
  step_height: 0.20000000000000001
  step_duration: 653060.82221535966
  speed: 6.8906292445086174e-07
  max_abs_torque: 200.53993672839749
  min_normal_force_mg: 0.30615434094367627
  max_friction_ratio: 2.4227591770901031
  swing_clearance_mid: 0.22190692508353599
  cost_of_transport: 2.0441371299226243
  torque_cost: 16887287262.90658
  zero_dynamics_eigenvalue: 0.49128637786085899
  impact_friction_ratio: 0.10325035569664991
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.50648e+10
  max_constraint_violation: 358.201
  feasible: false
  evaluations: 481
  seconds: 0.10372
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.45
  settings.step_height: 0.2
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
  constraint.periodicity: -1.23496
  constraint.eigenvalue: -0.408714
  constraint.phase_velocity: 358.201
  constraint.torque_q31: 0.718782
  constraint.torque_q32: -0.20409
  constraint.torque_q41: -0.503838
  constraint.torque_q42: -0.971428
  constraint.normal_force: -0.12472
  constraint.friction+: -0.588053
  constraint.friction-: 0.652611
  constraint.torso: 0.102457
  constraint.clearance: 0.255692
  constraint.corner_current_back: -4.50239
  constraint.corner_target_near: -1.63079
  constraint.clearance_mid: -3.43814
  constraint.swing_descent: -19.9936
  constraint.impact_friction+: -0.60006
  constraint.impact_friction-: -0.394652
  constraint.liftoff: -0.172763
  constraint.speed_min: 0.999997
