format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.44900995803454685
  theta_minus: 0.41294131634138986
bezier:
  degree: 5
  coefficients:
    q31: [-1.1657643432261067, -1.9231811725272863, -0.46964349287006257, 0.6469508238356384, 0.072422069300031228, 0.014648086835660712]
    q32: [0.014648086835660712, -0.46857279717767436, -0.048143051555159973, -1.5, -1.5, -1.1657643432261067]
    q41: [0.65207489496219961, 1.297745485057304, 0, 0, 0, 0.015152583590538402]
    q42: [0.015152583590538402, 0.15254834071902856, 1.8, 1.8, 1.29156614037919, 0.65207489496219961]
properties:
  dtheta_plus: 0.73461030196204868
  step_length: 0.64999999999999991
  step_height: 0.050000000000000003
  step_duration: 1.3665825428963434
  speed: 0.47563903357230508
  max_abs_torque: 78.499145946553625
  min_normal_force_mg: 0.8253942539075646
  max_friction_ratio: 0.49168483588094342
  swing_clearance_mid: 0.17571904033378688
  cost_of_transport: 0.42204744504133151
  torque_cost: 3465.8031709226898
  zero_dynamics_eigenvalue: 0.3991952750002844
  impact_friction_ratio: 0.13172330672093727
  liftoff_velocity: 0.18900193641117646
provenance:
  command: rcbf gait optimize --step-length 0.65 --step-height 0.05 --speed-min 0.3 --degree 5 --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --load 10 --init gaits/heights_grid_pull/m5/rabbit_0.65_+0.05.yaml --out gaits/heights_grid_pull/m10/rabbit_0.65_+0.05.yaml
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:45:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3465.79
  max_constraint_violation: 3.33385e-06
  feasible: true
  evaluations: 622
  seconds: 0.151348
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.05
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
  constraint.periodicity: -3.33385e-06
  constraint.eigenvalue: -0.500805
  constraint.phase_velocity: -2.39405
  constraint.torque_q31: -0.727742
  constraint.torque_q32: -0.981235
  constraint.torque_q41: -0.916698
  constraint.torque_q42: -0.995984
  constraint.normal_force: -0.625394
  constraint.friction+: -0.00686299
  constraint.friction-: -0.278033
  constraint.torso: 1.42338e-08
  constraint.contact_pull: 2.35987e-06
  constraint.reach: -0.391703
  constraint.clearance: -9.56593e-09
  constraint.corner_current_back: -3.08346
  constraint.corner_target_near: -2.24499
  constraint.clearance_mid: -2.51438
  constraint.swing_descent: -11.0183
  constraint.touchdown_forward: -2.9991e-08
  constraint.impact_friction+: -0.626313
  constraint.impact_friction-: -0.365123
  constraint.liftoff: -0.142256
  constraint.speed_min: -0.585516
