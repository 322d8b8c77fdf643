format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46682000967761239
  theta_minus: 0.38806404293399449
bezier:
  degree: 5
  coefficients:
    q31: [-1.3748731637163749, -2.121347146399895, -0.5382151344899847, 0.20613291497235131, -0.11952121304370858, 0.047873749042418978]
    q32: [0.047873749042418978, 0.16804377014196031, 1.3404445848059694, -1.5, -1.4739387422971122, -1.3748731637163749]
    q41: [1.1973138897024105, 1.5813834288852062, 3.6846526128625143e-16, 5.9656953991594e-17, 1.2362556263499254, 0.061588169408036464]
    q42: [0.061588169408036464, -1.2783380997507585, 1.7966327749975692, 1.5545757958347692, 1.4877927857632138, 1.1973138897024105]
properties:
  dtheta_plus: 0.71044740760654601
  step_length: 0.59999999999999987
  step_height: 0.14999999999999999
  step_duration: 1.3444178347542772
  speed: 0.44628982485170871
  max_abs_torque: 151.14482701679228
  min_normal_force_mg: 0.38278262131213803
  max_friction_ratio: 0.49999999360976422
  swing_clearance_mid: 0.1753223952030793
  cost_of_transport: 0.96294916312210521
  torque_cost: 15017.943175120414
  zero_dynamics_eigenvalue: 0.46505375223614537
  impact_friction_ratio: 0.26533508701614816
  liftoff_velocity: 0.047392463633397663
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 15017.9
  max_constraint_violation: 4.95152e-06
  feasible: true
  evaluations: 2772
  seconds: 0.468731
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.15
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
  constraint.periodicity: -2.95606e-06
  constraint.eigenvalue: -0.434946
  constraint.phase_velocity: -2.32176
  constraint.torque_q31: -0.562848
  constraint.torque_q32: -0.850625
  constraint.torque_q41: 4.95152e-06
  constraint.torque_q42: -0.967133
  constraint.normal_force: -0.18278
  constraint.friction+: -0.382783
  constraint.friction-: 2.95292e-06
  constraint.torso: -8.79753e-09
  constraint.clearance: 8.90354e-10
  constraint.corner_current_back: -2.60491
  constraint.corner_target_near: -1.73807
  constraint.clearance_mid: -2.50645
  constraint.swing_descent: -14.1386
  constraint.impact_friction+: -0.226816
  constraint.impact_friction-: -0.739738
  constraint.liftoff: -0.0577193
  constraint.speed_min: -0.487682
