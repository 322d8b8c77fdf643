format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35257216399584657
  theta_minus: 0.25600560747512052
bezier:
  degree: 5
  coefficients:
    q31: [-1.1281350084977184, -1.6877378600824282, -0.79835893758775356, 0.32703971513883801, 0.19775927918628686, -0.10774690309633495]
    q32: [-0.10774690309633495, -0.66110091362062051, 1.4844149706542074, -1.4932174043147473, -1.5, -1.1281350084977184]
    q41: [0.91809828412974925, 1.0996095895449687, 1.3681567331627078e-19, 0, 4.9978914354943975e-18, 0.094477616268916473]
    q42: [0.094477616268916473, 0.24945227367871875, 1.8, 1.1319623020248113, 1.8, 0.91809828412974925]
properties:
  dtheta_plus: 0.48716507033664586
  step_length: 0.44999999999999984
  step_height: 0.10000000000000001
  step_duration: 1.4811431997915738
  speed: 0.30381937415863891
  max_abs_torque: 115.45667457999164
  min_normal_force_mg: 1.3048387144999254
  max_friction_ratio: 0.3555978255490998
  swing_clearance_mid: 0.23681581091668596
  cost_of_transport: 0.68582522541157287
  torque_cost: 8976.3054326943984
  zero_dynamics_eigenvalue: 0.54813496810857443
  impact_friction_ratio: 0.11142778998436453
  liftoff_velocity: 0.10403102589854657
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:06Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8976.3
  max_constraint_violation: 3.72772e-06
  feasible: true
  evaluations: 3578
  seconds: 0.642387
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -3.72772e-06
  constraint.eigenvalue: -0.351865
  constraint.phase_velocity: -0.521603
  constraint.torque_q31: -0.77026
  constraint.torque_q32: -0.763293
  constraint.torque_q41: -0.40754
  constraint.torque_q42: -0.9672
  constraint.normal_force: -1.10484
  constraint.friction+: -0.397907
  constraint.friction-: -0.289159
  constraint.torso: 1.79475e-08
  constraint.reach: -4.45508e-09
  constraint.clearance: -2.21593e-09
  constraint.corner_current_back: -3.2459
  constraint.corner_target_near: -2.40188
  constraint.clearance_mid: -3.73632
  constraint.swing_descent: -19.5431
  constraint.impact_friction+: -0.386182
  constraint.impact_friction-: -0.607667
  constraint.liftoff: -0.163286
  constraint.speed_min: -0.0128296
