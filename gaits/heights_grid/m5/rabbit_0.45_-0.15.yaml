format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1215151526034723
  theta_minus: 0.50288679473766928
bezier:
  degree: 5
  coefficients:
    q31: [-0.076836836884237286, 0.13932182942585103, 0.057765288799930203, 0.29969026853224418, 0.20607700307307084, 0.20413485753400609]
    q32: [0.20413485753400609, 0.10920424392478005, -0.53244760288561921, -0.49839167850719585, -0.34306820229775731, -0.076836836884237286]
    q41: [0.1377264751922698, -0.076333511718659736, 0, 0.13463339482382938, 0.5529432170452323, 0.82458698103806627]
    q42: [0.82458698103806627, 1.165805920221493, 1.8, 1.8, 1.0378193715151738, 0.1377264751922698]
properties:
  dtheta_plus: 0.91541519113631076
  step_length: 0.44999999999999996
  step_height: -0.14999999999999999
  step_duration: 0.6139271033389857
  speed: 0.73298604598586714
  max_abs_torque: 21.546244590722093
  min_normal_force_mg: 0.1961338554212442
  max_friction_ratio: 0.32404075777431796
  swing_clearance_mid: 0.23192356464588806
  cost_of_transport: 0.21648298275098768
  torque_cost: 148.67258114471579
  zero_dynamics_eigenvalue: 0.29351110340550424
  impact_friction_ratio: 0.21502106000293306
  liftoff_velocity: 0.71946542325876428
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 148.672
  max_constraint_violation: 7.82524e-06
  feasible: true
  evaluations: 630
  seconds: 0.102264
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -7.82524e-06
  constraint.eigenvalue: -0.606489
  constraint.phase_velocity: -10.7545
  constraint.torque_q31: -0.997382
  constraint.torque_q32: -0.991567
  constraint.torque_q41: -0.985985
  constraint.torque_q42: -0.979367
  constraint.normal_force: 3.55565e-06
  constraint.friction+: -0.0587162
  constraint.friction-: -0.122126
  constraint.torso: -0.810764
  constraint.reach: -0.4
  constraint.clearance: -1.29843e-07
  constraint.corner_previous_front: -0.10646
  constraint.corner_current_front: -3.45388
  constraint.clearance_mid: -3.63847
  constraint.swing_descent: -6.06294
  constraint.impact_friction+: -0.699044
  constraint.impact_friction-: -0.278611
  constraint.liftoff: -0.321676
  constraint.speed_min: -1.4433
