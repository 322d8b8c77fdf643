format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.32628148024114045
  theta_minus: 0.17658228971434925
bezier:
  degree: 5
  coefficients:
    q31: [-1.0369817467291735, -1.7389227541590611, -1.2027275006819402, 0.30297825687449098, 0.58409453295609615, -0.10983148708168984]
    q32: [-0.10983148708168984, -0.92318100149691662, 1.4999999998482596, -1.5, -1.5, -1.0369817467291735]
    q41: [1.2000012, 1.36327990148797, 0, 0, 5.5876584217920112e-10, 0.3514282206160117]
    q42: [0.3514282206160117, 0.72535542187232438, 1.7999999998509697, 1.7999999999972627, 1.7999999994650229, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999998
  step_height: 0.14999999999999999
  step_duration: 502863.76995549054
  speed: 6.9601355458751616e-07
  max_abs_torque: 375.44823933396071
  min_normal_force_mg: 0.71602839498909276
  max_friction_ratio: 2.0636411304786617
  swing_clearance_mid: 0.34395165947287248
  cost_of_transport: 2.9212276294531119
  torque_cost: 25632629333.55735
  zero_dynamics_eigenvalue: 0.54482460846131098
  impact_friction_ratio: 0.50000163788178253
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 35729.3
  max_constraint_violation: 0.593122
  feasible: false
  evaluations: 1442
  seconds: 0.47092
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.15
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
  constraint.periodicity: -0.479222
  constraint.eigenvalue: -0.355175
  constraint.phase_velocity: 0.286188
  constraint.torque_q31: 0.593122
  constraint.torque_q32: -0.200659
  constraint.torque_q41: 0.0260829
  constraint.torque_q42: -0.937325
  constraint.normal_force: -0.826037
  constraint.friction+: -0.158611
  constraint.friction-: 0.257569
  constraint.torso: 0.00215254
  constraint.clearance: 0.0542643
  constraint.corner_current_back: -4.84739
  constraint.corner_target_near: -2.95657
  constraint.clearance_mid: -5.87903
  constraint.swing_descent: -32.0036
  constraint.impact_friction+: 1.46497e-06
  constraint.impact_friction-: -0.894428
  constraint.liftoff: -0.221999
