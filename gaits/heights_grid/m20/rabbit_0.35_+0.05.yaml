format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28000575217591456
  theta_minus: 0.17527511214222638
bezier:
  degree: 5
  coefficients:
    q31: [-0.85445072650501941, -0.8872026529809669, -0.33508860415971509, 0.19851630558799979, -0.18154679181527938, -0.19276690611459668]
    q32: [-0.19276690611459668, -0.44427131223949889, -0.17262551802062184, -1.3881707481267311, -1.4999970000014999, -0.85445072650501941]
    q41: [0.60272118412246234, 0.52648160059623828, 4.5210891779466633e-16, 4.9432165175403164e-16, 0, 0.18991527197789865]
    q42: [0.18991527197789865, 0.51851410598724734, 1.8, 1.8, 1.8, 0.60272118412246234]
properties:
  dtheta_plus: 0.55010844840853157
  step_length: 0.34999999999999992
  step_height: 0.050000000000000003
  step_duration: 1.1666695247854599
  speed: 0.29999926505696783
  max_abs_torque: 60.6452011888287
  min_normal_force_mg: 1.010044405969486
  max_friction_ratio: 0.30468348937578588
  swing_clearance_mid: 0.2170570795573965
  cost_of_transport: 0.4939959409600741
  torque_cost: 3122.5937396491418
  zero_dynamics_eigenvalue: 0.60285947154669506
  impact_friction_ratio: 0.084914947417966666
  liftoff_velocity: 0.30552729762781422
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3122.59
  max_constraint_violation: 7.49021e-06
  feasible: true
  evaluations: 1429
  seconds: 0.268737
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 6.85025e-07
  constraint.eigenvalue: -0.297141
  constraint.phase_velocity: -0.44076
  constraint.torque_q31: -0.836873
  constraint.torque_q32: -0.950134
  constraint.torque_q41: -0.854667
  constraint.torque_q42: -0.968958
  constraint.normal_force: -0.810045
  constraint.friction+: -0.197279
  constraint.friction-: -0.534939
  constraint.torso: -0.464303
  constraint.reach: -0.4
  constraint.clearance: 7.07117e-07
  constraint.corner_current_back: -4.18516
  constraint.corner_target_near: -1.05496
  constraint.clearance_mid: -3.34114
  constraint.swing_descent: -17.4282
  constraint.impact_friction+: -0.582818
  constraint.impact_friction-: -0.413597
  constraint.liftoff: -0.347394
  constraint.speed_min: 7.49021e-06
