format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26905889192496224
  theta_minus: 0.5792217993387424
bezier:
  degree: 5
  coefficients:
    q31: [-0.34665156388651341, -0.17959024296623183, 0.071482841352434157, 0.073949159824692565, 0.29474962745004202, 0.55321965928193728]
    q32: [0.55321965928193728, 0.45164660984019145, 0.48731367302512096, -0.91667334600915673, -0.8412147133586253, -0.34665156388651341]
    q41: [0.13666948105397797, -0.0040345583532952756, 0, 1.6940658945086007e-21, 0, 0.033488417244485931]
    q42: [0.033488417244485931, 0.3391355260709451, 0.40464740061759558, 1.8, 1.3589223607414564, 0.13666948105397797]
properties:
  dtheta_plus: 1.0691481278411172
  step_length: 0.64999999999999991
  step_height: -0.10000000000000001
  step_duration: 0.88691856095271981
  speed: 0.73287450349643812
  max_abs_torque: 27.510623512469543
  min_normal_force_mg: 0.43076961028725386
  max_friction_ratio: 0.50001585866070664
  swing_clearance_mid: 0.12979504643510276
  cost_of_transport: 0.18126350546805828
  torque_cost: 203.51745941171629
  zero_dynamics_eigenvalue: 0.35841906538033774
  impact_friction_ratio: 0.35746540690481982
  liftoff_velocity: 0.60365972782531785
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 203.516
  max_constraint_violation: 6.54404e-06
  feasible: true
  evaluations: 4403
  seconds: 0.767356
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.1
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
  constraint.periodicity: -5.43274e-06
  constraint.eigenvalue: -0.541581
  constraint.phase_velocity: -8.59675
  constraint.torque_q31: -0.982477
  constraint.torque_q32: -0.990381
  constraint.torque_q41: -0.999063
  constraint.torque_q42: -0.966363
  constraint.normal_force: -0.230768
  constraint.friction+: 6.54404e-06
  constraint.friction-: -0.430774
  constraint.torso: -0.838607
  constraint.reach: -0.4
  constraint.clearance: 8.24342e-07
  constraint.corner_previous_front: -0.206453
  constraint.corner_current_front: -1.91195
  constraint.clearance_mid: -1.5959
  constraint.swing_descent: -2.50859
  constraint.impact_friction+: -0.807429
  constraint.impact_friction-: -0.134217
  constraint.liftoff: -0.249972
  constraint.speed_min: -1.44294
