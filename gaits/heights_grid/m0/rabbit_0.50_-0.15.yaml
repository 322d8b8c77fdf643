format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12863677123049305
  theta_minus: 0.55513026795896836
bezier:
  degree: 5
  coefficients:
    q31: [-0.050002463864995211, 0.15900006330089581, 0.20523132129641103, 0.44094674407250128, 0.35131025513821407, 0.3693058058343649]
    q32: [0.3693058058343649, 0.2859442334468496, -0.22385753770020816, -0.41392118235343678, -0.30106369777562086, -0.050002463864995211]
    q41: [0.14891160149655655, -0.021713352691816373, 4.5478128903595219e-19, 0.020284292833909846, 0.43137146960904937, 0.67782914047675924]
    q42: [0.67782914047675924, 1.011381677158103, 1.8, 1.8, 1.0600212941547444, 0.14891160149655655]
properties:
  dtheta_plus: 1.0839180009351754
  step_length: 0.50000000000000011
  step_height: -0.14999999999999999
  step_duration: 0.58248747699897152
  speed: 0.85838755294113034
  max_abs_torque: 22.120625577362446
  min_normal_force_mg: 0.1954037022345127
  max_friction_ratio: 0.44220067049200684
  swing_clearance_mid: 0.23996557191436541
  cost_of_transport: 0.17206019448247237
  torque_cost: 111.24998264712667
  zero_dynamics_eigenvalue: 0.3114364729553768
  impact_friction_ratio: 0.25946761611829444
  liftoff_velocity: 0.75370932817928915
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 111.25
  max_constraint_violation: 5.2787e-06
  feasible: true
  evaluations: 633
  seconds: 0.153313
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.15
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
  constraint.periodicity: -5.2787e-06
  constraint.eigenvalue: -0.588564
  constraint.phase_velocity: -17.1475
  constraint.torque_q31: -0.997595
  constraint.torque_q32: -0.996129
  constraint.torque_q41: -0.988122
  constraint.torque_q42: -0.978252
  constraint.normal_force: 2.6136e-06
  constraint.friction+: -0.0211826
  constraint.friction-: -0.134093
  constraint.torso: -0.74485
  constraint.clearance: -5.27331e-08
  constraint.corner_previous_front: -0.128445
  constraint.corner_current_front: -3.39879
  constraint.clearance_mid: -3.79931
  constraint.swing_descent: -5.41555
  constraint.impact_friction+: -0.735125
  constraint.impact_friction-: -0.232823
  constraint.liftoff: -0.316716
  constraint.speed_min: -1.8613
