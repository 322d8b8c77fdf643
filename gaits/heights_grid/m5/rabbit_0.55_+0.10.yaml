format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.39997390409763511
  theta_minus: 0.35205253979750317
bezier:
  degree: 5
  coefficients:
    q31: [-1.2384669472419285, -1.938620584343675, -0.46106327371631262, 0.40606132841799997, 0.29181827543864775, -0.054372773193286539]
    q32: [-0.054372773193286539, -0.68485132705721563, 0.95859617193807556, -1.5, -1.5, -1.2384669472419285]
    q41: [0.98316138796730224, 1.3169700283359822, 1.6080391108030858e-21, 0, 0, 0.11902592766029473]
    q42: [0.11902592766029473, 0.3191057816491859, 1.8, 1.7160839409450599, 1.8, 0.98316138796730224]
properties:
  dtheta_plus: 0.64612907631313587
  step_length: 0.54999999999999993
  step_height: 0.10000000000000001
  step_duration: 1.3849023991497424
  speed: 0.3971398997775375
  max_abs_torque: 90.300611826917077
  min_normal_force_mg: 0.80865361463129437
  max_friction_ratio: 0.3789321672230534
  swing_clearance_mid: 0.23551144649641204
  cost_of_transport: 0.56372109625642963
  torque_cost: 4939.2863495280008
  zero_dynamics_eigenvalue: 0.42655606876965385
  impact_friction_ratio: 0.054646767251776793
  liftoff_velocity: 0.12850761030269664
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4939.28
  max_constraint_violation: 1.75999e-06
  feasible: true
  evaluations: 4510
  seconds: 0.730753
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -1.75999e-06
  constraint.eigenvalue: -0.473444
  constraint.phase_velocity: -0.983007
  constraint.torque_q31: -0.8073
  constraint.torque_q32: -0.853668
  constraint.torque_q41: -0.63759
  constraint.torque_q42: -0.978201
  constraint.normal_force: -0.608653
  constraint.friction+: -0.266435
  constraint.friction-: -0.185421
  constraint.torso: -3.41616e-13
  constraint.reach: -0.369786
  constraint.clearance: 1.31284e-13
  constraint.corner_current_back: -4.22039
  constraint.corner_target_near: -2.11583
  constraint.clearance_mid: -3.71023
  constraint.swing_descent: -16.6739
  constraint.impact_friction+: -0.44469
  constraint.impact_friction-: -0.55382
  constraint.liftoff: -0.143987
  constraint.speed_min: -0.323833
