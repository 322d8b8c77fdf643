format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.61860253469340543
  theta_minus: 0.23921966617741985
bezier:
  degree: 5
  coefficients:
    q31: [-1.4682512410324562, -2.4929371725921419, -0.31822500094049166, -0.15658307061294033, 0.23318149901548674, -0.15971012903353654]
    q32: [-0.15971012903353654, -0.93472203169980472, 1.3624151268554463, -1.5, -1.499999999220996, -1.4682512410324562]
    q41: [0.96874871495215187, 1.5479347304467361, 2.368874626688373e-10, 0.11180603171415494, 0, 0.067310892695962993]
    q42: [0.067310892695962993, 0.21288083384778303, 1.8, 1.1785434115125977, 1.451689908477068, 0.96874871495215187]
properties:
  dtheta_plus: 0
  step_length: 0.60000000000000009
  step_height: 0.20000000000000001
  step_duration: 857822.20087082323
  speed: 6.9944564198840571e-07
  max_abs_torque: 75.938879132066319
  min_normal_force_mg: 0.7982714681139863
  max_friction_ratio: 0.40357234158562988
  swing_clearance_mid: 0.15999126171699787
  cost_of_transport: 0.66902860085982419
  torque_cost: 3397066861.8287659
  zero_dynamics_eigenvalue: 0.37928318633268371
  impact_friction_ratio: 0.12607068403978636
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5.688e+08
  max_constraint_violation: 11.0294
  feasible: false
  evaluations: 2675
  seconds: 0.793296
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -0.734649
  constraint.eigenvalue: -0.520717
  constraint.phase_velocity: 11.0294
  constraint.torque_q31: 0.24971
  constraint.torque_q32: -0.802181
  constraint.torque_q41: -0.335233
  constraint.torque_q42: -0.969466
  constraint.normal_force: -0.383811
  constraint.friction+: -0.226583
  constraint.friction-: 0.108476
  constraint.torso: 0.108908
  constraint.contact_pull: 0.758633
  constraint.reach: -0.4
  constraint.clearance: 0.213018
  constraint.corner_current_back: -2.76981
  constraint.corner_target_near: -1.15163
  constraint.clearance_mid: -2.19983
  constraint.swing_descent: -12.9007
  constraint.touchdown_forward: 0.00147998
  constraint.impact_friction+: -0.621154
  constraint.impact_friction-: -0.370993
  constraint.liftoff: -0.0897546
  constraint.speed_min: 0.999994
