format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14076207385388365
  theta_minus: 0.31102150133605833
bezier:
  degree: 5
  coefficients:
    q31: [-0.160462542538684, 0.053742101599001918, 0.069014766452207846, 0.022549120527028163, 0.13440362896542468, 0.12012428503572881]
    q32: [0.12012428503572881, -0.0094800685712873867, -0.42273108534806941, -0.90990309602097796, -0.47664751115548082, -0.160462542538684]
    q41: [0.13088447124706809, -0.077906501567428815, 0, 2.0497535579064026e-21, 0.16839507768907166, 0.47327796647812648]
    q42: [0.47327796647812648, 0.91810515186211372, 1.7721786421410024, 1.8, 0.93778562348348526, 0.13088447124706809]
properties:
  dtheta_plus: 0.86988781977061602
  step_length: 0.35000000000000009
  step_height: -0.050000000000000003
  step_duration: 0.59120226596737879
  speed: 0.59201396907249393
  max_abs_torque: 15.808959665709267
  min_normal_force_mg: 0.19999806309810156
  max_friction_ratio: 0.34230377649360605
  swing_clearance_mid: 0.20770415746205126
  cost_of_transport: 0.16341317223264018
  torque_cost: 78.537518694756997
  zero_dynamics_eigenvalue: 0.47988189180100921
  impact_friction_ratio: 0.21404056133847643
  liftoff_velocity: 0.69988823045601611
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 78.5372
  max_constraint_violation: 7.26074e-06
  feasible: true
  evaluations: 4284
  seconds: 0.684447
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
  constraint.periodicity: -5.52907e-06
  constraint.eigenvalue: -0.420118
  constraint.phase_velocity: -6.71488
  constraint.torque_q31: -0.998959
  constraint.torque_q32: -0.988892
  constraint.torque_q41: -0.998478
  constraint.torque_q42: -0.995358
  constraint.normal_force: 7.26074e-06
  constraint.friction+: -0.0327563
  constraint.friction-: -0.167236
  constraint.torso: -0.916982
  constraint.reach: -0.4
  constraint.clearance: -1.57219e-08
  constraint.corner_previous_front: -0.48423
  constraint.corner_current_front: -2.95122
  constraint.clearance_mid: -3.15408
  constraint.swing_descent: -5.03102
  constraint.impact_friction+: -0.698226
  constraint.impact_friction-: -0.279626
  constraint.liftoff: -0.459327
  constraint.speed_min: -0.973393
