format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40107201479637145
  theta_minus: 0.30935439512659785
bezier:
  degree: 5
  coefficients:
    q31: [-1.1351676253454499, -2.0116661847188206, -1.0698342380968118, 0.90730075025956358, 0.73642345853488644, 0.070810035681099393]
    q32: [0.070810035681099393, -0.77631955345096015, 1.4999999994113888, -1.5, -1.499999999978203, -1.1351676253454499]
    q41: [1.2000012, 1.5027690638641791, 0, 0, 1.7117474733659155e-10, 0.20889869779283962]
    q42: [0.20889869779283962, 0.45972024735557926, 1.7999999999928968, 1.8, 1.4872655125340541, 1.2000012]
properties:
  dtheta_plus: 0.42485978078064562
  step_length: 0.5
  step_height: 0.14999999999999999
  step_duration: 490195.03138340812
  speed: 1.020002178702058e-06
  max_abs_torque: 133.44805695791234
  min_normal_force_mg: 1.1544723865780853
  max_friction_ratio: 0.48583804477876186
  swing_clearance_mid: 0.25670709921158041
  cost_of_transport: 1.5019653384572982
  torque_cost: 6028655611.4722023
  zero_dynamics_eigenvalue: 0.49953774951169672
  impact_friction_ratio: 0.49026698595926305
  liftoff_velocity: 0.056434126501398285
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 23524.6
  max_constraint_violation: 0.171899
  feasible: false
  evaluations: 1335
  seconds: 0.251387
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -0.145011
  constraint.eigenvalue: -0.400462
  constraint.phase_velocity: -0.230499
  constraint.torque_q31: 0.0829137
  constraint.torque_q32: -0.522791
  constraint.torque_q41: -0.000483925
  constraint.torque_q42: -0.958121
  constraint.normal_force: -0.718482
  constraint.friction+: -0.228359
  constraint.friction-: 0.171899
  constraint.torso: 0.000778706
  constraint.clearance: 0.010305
  constraint.corner_current_back: -4.13173
  constraint.corner_target_near: -3.53751
  constraint.clearance_mid: -4.13414
  constraint.swing_descent: -22.9817
  constraint.impact_friction+: -0.00873923
  constraint.impact_friction-: -0.889156
  constraint.liftoff: -0.112224
  constraint.speed_min: 0.0138794
