format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.092739569006947617
  theta_minus: 0.40424072656430804
bezier:
  degree: 5
  coefficients:
    q31: [-0.051537512225478158, 0.15616313324191466, -0.080314932214252871, 0.18716182442363299, 0.057288391784409864, 0.0022665489613789142]
    q32: [0.0022665489613789142, -0.12882099859512802, -0.88828651061186836, -0.52393098974763785, -0.30964397612782674, -0.051537512225478158]
    q41: [0.11497443763279229, -0.13422155401785252, 2.8498357335921931e-17, 0.23568636598514647, 0.68668553664010745, 1.0013269064015895]
    q42: [1.0013269064015895, 1.3874022581174212, 1.8, 1.8, 0.96236773038835066, 0.11497443763279229]
properties:
  dtheta_plus: 0.66190188352189694
  step_length: 0.35000000000000003
  step_height: -0.14999999999999999
  step_duration: 0.63962308806790169
  speed: 0.54719725808716335
  max_abs_torque: 16.263224002835337
  min_normal_force_mg: 0.19944173485879524
  max_friction_ratio: 0.22709541295598304
  swing_clearance_mid: 0.22593813139588037
  cost_of_transport: 0.31843364959908205
  torque_cost: 227.82573578103023
  zero_dynamics_eigenvalue: 0.27277692188902003
  impact_friction_ratio: 0.14478906137944383
  liftoff_velocity: 0.68460461484569046
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 227.826
  max_constraint_violation: 2.51688e-06
  feasible: true
  evaluations: 884
  seconds: 0.192519
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 2.96434e-07
  constraint.eigenvalue: -0.627223
  constraint.phase_velocity: -4.43661
  constraint.torque_q31: -0.996657
  constraint.torque_q32: -0.991192
  constraint.torque_q41: -0.99243
  constraint.torque_q42: -0.988245
  constraint.normal_force: 2.51688e-06
  constraint.friction+: -0.0902324
  constraint.friction-: -0.0914743
  constraint.torso: -0.835518
  constraint.reach: -0.4
  constraint.clearance: -1.36863e-09
  constraint.corner_previous_front: -0.129469
  constraint.corner_current_front: -3.46971
  constraint.clearance_mid: -3.51876
  constraint.swing_descent: -8.04553
  constraint.impact_friction+: -0.638135
  constraint.impact_friction-: -0.351545
  constraint.liftoff: -0.366459
  constraint.speed_min: -0.82399
