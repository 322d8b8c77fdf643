format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.49954869098050608
  theta_minus: 0.38910129102030849
bezier:
  degree: 5
  coefficients:
    q31: [-1.3705909045966713, -1.673399775081962, -1.0369143393020732, 0.32924871992276589, -0.66975995688471246, -0.13805911409299848]
    q32: [-0.13805911409299848, 0.37614843083756305, 0.41939976433852932, -1.5, -1.5, -1.3705909045966713]
    q41: [0.86746263839562432, 1.3009557974113333, 9.4286625490665188e-17, 0, 1.2389587560560911, 0.17969902138990781]
    q42: [0.17969902138990781, -1.0273008155701859, 1.7999999999999998, 1.8, 1.3229051692913618, 0.86746263839562432]
properties:
  dtheta_plus: 1.1644506539429671
  step_length: 0.65000000000000013
  step_height: 0.10000000000000001
  step_duration: 1.2028572781723528
  speed: 0.54037998671598353
  max_abs_torque: 140.20790197557699
  min_normal_force_mg: 0.20000003570959815
  max_friction_ratio: 0.49999999165619136
  swing_clearance_mid: 0.17462164853899459
  cost_of_transport: 0.61972638457954887
  torque_cost: 6901.6633651443717
  zero_dynamics_eigenvalue: 0.58493429515257267
  impact_friction_ratio: 0.36009568888837351
  liftoff_velocity: 0.068784510080546535
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6901.66
  max_constraint_violation: 1.34221e-06
  feasible: true
  evaluations: 1602
  seconds: 0.268543
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -8.52247e-07
  constraint.eigenvalue: -0.315066
  constraint.phase_velocity: -4.14319
  constraint.torque_q31: -0.655928
  constraint.torque_q32: -0.723871
  constraint.torque_q41: -0.126297
  constraint.torque_q42: -0.883709
  constraint.normal_force: 1.34221e-06
  constraint.friction+: -0.179865
  constraint.friction-: 5.84659e-07
  constraint.torso: -1.10542e-10
  constraint.reach: -0.4
  constraint.clearance: 1.27153e-10
  constraint.corner_current_back: -2.83314
  constraint.corner_target_near: -6.77056e-09
  constraint.clearance_mid: -2.49243
  constraint.swing_descent: -5.33807
  constraint.impact_friction+: -0.809229
  constraint.impact_friction-: -0.13163
  constraint.liftoff: -0.0509412
  constraint.speed_min: -0.801281
