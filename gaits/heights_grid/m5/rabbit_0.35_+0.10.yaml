format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28909194371342778
  theta_minus: 0.19041999748864605
bezier:
  degree: 5
  coefficients:
    q31: [-1.0308647659773404, -1.8528755634407199, -0.34745097843141082, -0.12870931680491465, 0.44995197706332396, -0.22249838332238533]
    q32: [-0.22249838332238533, -1.2399258082504878, 0.66573360717881291, -1.5, -1.4999970000014999, -1.0308647659773404]
    q41: [0.99033793624894706, 1.0555214320164403, 3.2769587146900744e-18, 2.2951718252526795e-16, 0, 0.3326290533431846]
    q42: [0.3326290533431846, 0.75843754835941712, 1.8, 1.774619932183181, 1.8, 0.99033793624894706]
properties:
  dtheta_plus: 0.28870414282455792
  step_length: 0.35000000000000003
  step_height: 0.10000000000000001
  step_duration: 1.1666737626922843
  speed: 0.29999817531879663
  max_abs_torque: 64.59149315683139
  min_normal_force_mg: 0.93561934622143217
  max_friction_ratio: 0.21514940949796568
  swing_clearance_mid: 0.25194400330293365
  cost_of_transport: 0.90477421337329333
  torque_cost: 7124.8411382801723
  zero_dynamics_eigenvalue: 0.5586262126670295
  impact_friction_ratio: 0.39814117749055056
  liftoff_velocity: 0.14185621376526295
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7124.86
  max_constraint_violation: 4.02139e-06
  feasible: true
  evaluations: 3788
  seconds: 0.923922
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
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
  constraint.periodicity: -1.68105e-07
  constraint.eigenvalue: -0.341374
  constraint.phase_velocity: -1.08375
  constraint.torque_q31: -0.853146
  constraint.torque_q32: -0.969287
  constraint.torque_q41: -0.814575
  constraint.torque_q42: -0.991327
  constraint.normal_force: -0.735619
  constraint.friction+: -0.409538
  constraint.friction-: -0.359761
  constraint.torso: 7.47766e-07
  constraint.clearance: -3.53767e-07
  constraint.corner_current_back: -4.60669
  constraint.corner_target_near: -3.27702
  constraint.clearance_mid: -4.03888
  constraint.swing_descent: -32.0725
  constraint.impact_friction+: -0.0946341
  constraint.impact_friction-: -0.834437
  constraint.liftoff: -0.362812
  constraint.speed_min: 4.02139e-06
