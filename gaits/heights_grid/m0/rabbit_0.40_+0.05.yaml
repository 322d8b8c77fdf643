format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29617094818675893
  theta_minus: 0.22479551563887254
bezier:
  degree: 5
  coefficients:
    q31: [-0.97439622645044588, -0.95718729111286838, -0.56526436162666938, 0.30585708499016184, -0.21079990705412022, -0.21091232080980626]
    q32: [-0.21091232080980626, -0.3817271413831349, -0.72375463185593503, -0.90411677582777328, -1.4999970000014999, -0.97439622645044588]
    q41: [0.62663072362702232, 0.52837621103788224, 6.4850155342857478e-16, 3.1553544296175108e-16, 0, 0.14159583999700603]
    q42: [0.14159583999700603, 0.37149862064302119, 1.8, 1.8, 1.8, 0.62663072362702232]
properties:
  dtheta_plus: 0.7500087260355891
  step_length: 0.39999999999999997
  step_height: 0.050000000000000003
  step_duration: 1.0691553109322776
  speed: 0.37412712251432362
  max_abs_torque: 40.1593656106064
  min_normal_force_mg: 0.48889469579093459
  max_friction_ratio: 0.50001510422877082
  swing_clearance_mid: 0.21378205467913475
  cost_of_transport: 0.29071799605076326
  torque_cost: 960.06668633220704
  zero_dynamics_eigenvalue: 0.50321237308743605
  impact_friction_ratio: 0.19093510868467378
  liftoff_velocity: 0.39839044797259232
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 960.067
  max_constraint_violation: 7.20452e-06
  feasible: true
  evaluations: 579
  seconds: 0.0918791
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.05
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
  constraint.periodicity: 7.9721e-07
  constraint.eigenvalue: -0.396788
  constraint.phase_velocity: -1.81606
  constraint.torque_q31: -0.942657
  constraint.torque_q32: -0.928321
  constraint.torque_q41: -0.952292
  constraint.torque_q42: -0.970764
  constraint.normal_force: -0.288895
  constraint.friction+: 7.20452e-06
  constraint.friction-: -0.328459
  constraint.torso: -0.304668
  constraint.reach: -0.4
  constraint.clearance: 7.65159e-07
  constraint.corner_current_back: -4.20735
  constraint.corner_target_near: -0.168337
  constraint.clearance_mid: -3.27564
  constraint.swing_descent: -13.8451
  constraint.impact_friction+: -0.678675
  constraint.impact_friction-: -0.303581
  constraint.liftoff: -0.375112
  constraint.speed_min: -0.247085
