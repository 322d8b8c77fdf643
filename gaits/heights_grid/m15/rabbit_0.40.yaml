format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2388424572681935
  theta_minus: 0.26856441863181102
bezier:
  degree: 5
  coefficients:
    q31: [-0.44238610326751782, -0.24586683676729673, -0.06754964458569597, 0.054734107532958994, 0.020853352495307346, 0.16984712076576503]
    q32: [0.16984712076576503, 0.21193196916504348, 0.31520007707081288, -0.78839308055347834, -0.84914746678764785, -0.44238610326751782]
    q41: [0.25147513006658412, 0.079694464426894401, 2.096620287924677e-17, 2.0034757804842659e-17, 1.9309677749658276e-17, 0.041822433800027446]
    q42: [0.041822433800027446, 0.14777051851042239, 0.26715319553449118, 1.8, 1.1702673222740401, 0.25147513006658412]
properties:
  dtheta_plus: 0.91412597159955478
  step_length: 0.40000000000000008
  step_duration: 0.9368520964242647
  speed: 0.42696173870635745
  max_abs_torque: 21.200650607064791
  min_normal_force_mg: 0.97949073954508581
  max_friction_ratio: 0.36084989726448641
  swing_clearance_mid: 0.091414841148259263
  cost_of_transport: 0.15760428159335474
  torque_cost: 224.12289097810779
  zero_dynamics_eigenvalue: 0.67890940834291935
  impact_friction_ratio: 0.34488019166032702
  liftoff_velocity: 0.41899709841243715
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 224.122
  max_constraint_violation: 3.0472e-06
  feasible: true
  evaluations: 735
  seconds: 0.113055
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -3.0472e-06
  constraint.eigenvalue: -0.221091
  constraint.phase_velocity: -1.90434
  constraint.torque_q31: -0.980023
  constraint.torque_q32: -0.983686
  constraint.torque_q41: -0.994551
  constraint.torque_q42: -0.990639
  constraint.normal_force: -0.779489
  constraint.friction+: -0.136295
  constraint.friction-: -0.382186
  constraint.torso: -0.841281
  constraint.reach: -0.4
  constraint.clearance: -3.9004e-07
  constraint.clearance_mid: -0.828297
  constraint.swing_descent: -3.32834
  constraint.impact_friction+: -0.798714
  constraint.impact_friction-: -0.146644
  constraint.liftoff: -0.322918
  constraint.speed_min: -0.423228
