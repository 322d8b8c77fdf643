format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26718935199717159
  theta_minus: 0.5819467184742827
bezier:
  degree: 5
  coefficients:
    q31: [-0.44340923314351488, -0.32545951017701025, -0.0021162858920714504, 0.19227398191029321, 0.29846736877367719, 0.48807684602485113]
    q32: [0.48807684602485113, 0.40196514940701272, -0.010680058808697242, -0.68742660942934986, -0.78719421006275236, -0.44340923314351488]
    q41: [0.18604680090243778, 0.10431353829518807, 0, 7.9229445947752788e-15, 0, 0.021346783508614315]
    q42: [0.021346783508614315, 0.2519355837120576, 1.8, 1.7999999999999972, 1.2836925646824404, 0.18604680090243778]
properties:
  dtheta_plus: 1.1902479943426227
  step_length: 0.64999999999999991
  step_height: -0.10000000000000001
  step_duration: 0.78422564251323246
  speed: 0.82884308388198658
  max_abs_torque: 19.251868277033164
  min_normal_force_mg: 0.35539590997565118
  max_friction_ratio: 0.50002182825392971
  swing_clearance_mid: 0.24613448959144071
  cost_of_transport: 0.14146572986511138
  torque_cost: 137.58153974233508
  zero_dynamics_eigenvalue: 0.38024249636869711
  impact_friction_ratio: 0.43278596857665319
  liftoff_velocity: 0.65234190247890922
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 137.582
  max_constraint_violation: 7.81133e-06
  feasible: true
  evaluations: 546
  seconds: 0.129014
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.1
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
  constraint.periodicity: 8.04489e-07
  constraint.eigenvalue: -0.519758
  constraint.phase_velocity: -13.4064
  constraint.torque_q31: -0.988519
  constraint.torque_q32: -0.991189
  constraint.torque_q41: -0.99859
  constraint.torque_q42: -0.983527
  constraint.normal_force: -0.155396
  constraint.friction+: 7.81133e-06
  constraint.friction-: -0.288998
  constraint.torso: -0.80341
  constraint.clearance: 1.144e-06
  constraint.corner_previous_front: -0.552239
  constraint.corner_current_front: -3.30804
  constraint.clearance_mid: -3.92269
  constraint.swing_descent: -2.80151
  constraint.impact_friction+: -0.856054
  constraint.impact_friction-: -0.0616849
  constraint.liftoff: -0.280737
  constraint.speed_min: -1.76281
