format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2894321490458136
  theta_minus: 0.18977852165298956
bezier:
  degree: 5
  coefficients:
    q31: [-1.1213695135216064, -1.7016967398944409, -0.5881256296013273, -0.13607499448244467, 0.14237836843856139, -0.31151466943610295]
    q32: [-0.31151466943610295, -1.036952096132473, 1.3680646160175256, -1.4999999999999998, -1.4964197887349096, -1.1213695135216064]
    q41: [0.98698280311896314, 1.1393317198571176, 0, 0.093150179723693813, 0, 0.32569445634556266]
    q42: [0.32569445634556266, 0.75971474320748555, 1.8, 1.7665830897285859, 1.8, 0.98698280311896314]
properties:
  dtheta_plus: 0.3525915146234232
  step_length: 0.35000000000000003
  step_height: 0.10000000000000001
  step_duration: 1.1666691595147933
  speed: 0.29999935898328001
  max_abs_torque: 97.473195927016661
  min_normal_force_mg: 0.97178804252849538
  max_friction_ratio: 0.29370561513812221
  swing_clearance_mid: 0.3345782112106237
  cost_of_transport: 0.90483687303208904
  torque_cost: 9157.494333337263
  zero_dynamics_eigenvalue: 0.53110397029673773
  impact_friction_ratio: 0.25474645622563036
  liftoff_velocity: 0.12097282029302781
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9157.48
  max_constraint_violation: 5.51077e-06
  feasible: true
  evaluations: 2326
  seconds: 0.383062
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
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
  constraint.periodicity: 3.99137e-07
  constraint.eigenvalue: -0.368896
  constraint.phase_velocity: -1.73952
  constraint.torque_q31: -0.838637
  constraint.torque_q32: -0.862735
  constraint.torque_q41: -0.577733
  constraint.torque_q42: -0.979126
  constraint.normal_force: -0.771788
  constraint.friction+: -0.456865
  constraint.friction-: -0.330111
  constraint.torso: -3.1777e-07
  constraint.reach: -1.06316e-05
  constraint.clearance: 3.11375e-07
  constraint.corner_current_back: -4.67124
  constraint.corner_target_near: -2.18201
  constraint.clearance_mid: -5.69156
  constraint.swing_descent: -25.5155
  constraint.impact_friction+: -0.237663
  constraint.impact_friction-: -0.731388
  constraint.liftoff: -0.250968
  constraint.speed_min: 5.51077e-06
