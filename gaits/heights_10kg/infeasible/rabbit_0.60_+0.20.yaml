format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.56738003140981008
  theta_minus: 0.3132654557258796
bezier:
  degree: 5
  coefficients:
    q31: [-1.7673800313622188, -2.5127198316458883, -0.90262617654556199, 0.42534878280320404, -0.36918353395585013, -0.39250985166465258]
    q32: [-0.39250985166465258, -0.45034525408091114, 1.5, -1.5, -1.4999999999894869, -1.7673800313622188]
    q41: [1.2, 1.3732990116448196, 0, 0, 1.7999999962932713, 0.21155061487624643]
    q42: [0.21155061487624643, -1.0802721224119691, 1.8, 1.7999997877462657, 0.92883107678820143, 1.2]
properties:
  dtheta_plus: 0.78600660768813502
  step_length: 0.59999999999999987
  step_height: 0.20000000000000001
  step_duration: 523984.86464509438
  speed: 1.1450712424802424e-06
  max_abs_torque: 134.9141844397987
  min_normal_force_mg: 0.3705424014835188
  max_friction_ratio: 0.52274399811278294
  swing_clearance_mid: 0.16549163708602083
  cost_of_transport: 1.219354412989845
  torque_cost: 4978426748.087182
  zero_dynamics_eigenvalue: 0.48425846248511473
  impact_friction_ratio: 0.51073505728367807
  liftoff_velocity: 0.043392715676135174
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.61257e+09
  max_constraint_violation: 70.8133
  feasible: false
  evaluations: 625
  seconds: 0.148801
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -0.0662193
  constraint.eigenvalue: -0.415742
  constraint.phase_velocity: 70.8133
  constraint.torque_q31: -0.499744
  constraint.torque_q32: -0.635424
  constraint.torque_q41: -0.0382222
  constraint.torque_q42: -0.9207
  constraint.normal_force: -0.11225
  constraint.friction+: -0.35065
  constraint.friction-: 0.0525327
  constraint.clearance: 0.0646882
  constraint.corner_current_back: -2.0992
  constraint.corner_target_near: -1.2457
  constraint.clearance_mid: -2.30983
  constraint.swing_descent: -12.26
  constraint.impact_friction+: 0.00956032
  constraint.impact_friction-: -0.900131
  constraint.liftoff: -0.0677568
