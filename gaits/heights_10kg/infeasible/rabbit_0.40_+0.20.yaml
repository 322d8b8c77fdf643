format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.52787154780568279
  theta_minus: 0.087298496819376376
bezier:
  degree: 5
  coefficients:
    q31: [-1.2075830738941682, -2.6170961863693476, -0.4919989818354884, -0.93142884464956155, 0.5700190530980801, -0.25130969120877844]
    q32: [-0.25130969120877844, -1.7749316195764375, 1.4999999995387403, -1.4999999996507907, -1.4999999999706828, -1.2075830738941682]
    q41: [1.1999999999392532, 1.73476366964193, 8.7407702477666292e-12, 1.7999999988764013, 2.072486861663709e-11, 0.51779332381859211]
    q42: [0.51779332381859211, 1.3795403654433707, 1.7999999997888483, 0.6202774423413786, 1.7999999993719471, 1.1999999999392532]
properties:
  dtheta_plus: 0
  step_length: 0.40000000000000019
  step_height: 0.20000000000000001
  step_duration: 615170.04462506098
  speed: 6.5022671941673553e-07
  max_abs_torque: 1077.3219485402553
  min_normal_force_mg: -2.5418993872241167
  max_friction_ratio: 101.02021019870168
  swing_clearance_mid: 0.088472337677604845
  cost_of_transport: 5.159385461913959
  torque_cost: 225519763007.11075
  zero_dynamics_eigenvalue: 0.41361755831511215
  impact_friction_ratio: 0.21143472514967832
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.65722e+11
  max_constraint_violation: 58.0229
  feasible: false
  evaluations: 2577
  seconds: 0.710218
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -0.893203
  constraint.eigenvalue: -0.486382
  constraint.phase_velocity: 58.0229
  constraint.torque_q31: 49.6316
  constraint.torque_q32: 18.6536
  constraint.torque_q41: 7.50333
  constraint.torque_q42: 0.260292
  constraint.normal_force: 2.7419
  constraint.friction+: -0.0943879
  constraint.friction-: 5.36455
  constraint.torso: 0.0160971
  constraint.clearance: 0.142769
  constraint.corner_current_back: -1.53022
  constraint.corner_target_near: -1.56409
  constraint.clearance_mid: -0.769447
  constraint.swing_descent: -31.8067
  constraint.impact_friction+: -0.282324
  constraint.impact_friction-: -0.696047
  constraint.liftoff: -0.167268
