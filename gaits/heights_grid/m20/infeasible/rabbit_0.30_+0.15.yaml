format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35172309618924635
  theta_minus: 0.091046855344091404
bezier:
  degree: 5
  coefficients:
    q31: [-1.0223027468513823, -1.5536175811277058, 0.080301157102220536, 0.13728917776847752, 0.21910310233256899, -0.22644590888614441]
    q32: [-0.22644590888614441, -0.90183156998011116, 1.4858327405521246, -0.36465285725750685, -1.5, -1.0223027468513823]
    q41: [1.1767441702392354, 1.4983246708167111, 0, 0, 0, 0.47057039737543493]
    q42: [0.47057039737543493, 1.1146614371958004, 1.7999999999999885, 1.7999999999986229, 1.7999999999984644, 1.1767441702392354]
properties:
  dtheta_plus: 0
  step_length: 0.3000000000000001
  step_height: 0.14999999999999999
  step_duration: 442769.9515333391
  speed: 6.7755275388738995e-07
  max_abs_torque: 97.112592133159325
  min_normal_force_mg: 0.42950611630260221
  max_friction_ratio: 0.25769472292242224
  swing_clearance_mid: 0.35158073331110018
  cost_of_transport: 1.249529280560675
  torque_cost: 3731374139.2958317
  zero_dynamics_eigenvalue: 0.48375792075543333
  impact_friction_ratio: 0.33309846357014
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, height 0.15 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.07927e+09
  max_constraint_violation: 30.0701
  feasible: false
  evaluations: 1749
  seconds: 0.320373
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.15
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
  constraint.periodicity: -1.20704
  constraint.eigenvalue: -0.416242
  constraint.phase_velocity: 30.0701
  constraint.torque_q31: -0.910867
  constraint.torque_q32: -0.935325
  constraint.torque_q41: -0.150107
  constraint.torque_q42: -0.988163
  constraint.normal_force: -0.250426
  constraint.friction+: -0.182719
  constraint.friction-: -0.187529
  constraint.torso: -0.650087
  constraint.reach: -0.0109448
  constraint.clearance: 0.149813
  constraint.corner_current_back: -4.81122
  constraint.corner_target_near: -1.5983
  constraint.clearance_mid: -6.03161
  constraint.swing_descent: -31.3463
  constraint.impact_friction+: -0.158348
  constraint.impact_friction-: -0.790402
  constraint.liftoff: -0.163254
  constraint.speed_min: 0.999997
