format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.50144671086419679
  theta_minus: 0.041841271120254347
bezier:
  degree: 5
  coefficients:
    q31: [-1.1462826211628299, -2.2202757679964131, -0.58432759974182624, 0.38974804515374906, 0.60393106158197984, -0.22895342342481612]
    q32: [-0.22895342342481612, -1.4334960458648698, 1.4999999992224295, -1.4436519851948924, -1.5, -1.1462826211628299]
    q41: [1.2000012, 1.5023708549467498, 0, 0, 2.3951309581493607e-09, 0.4519187684928746]
    q42: [0.4519187684928746, 1.0402475599184402, 1.8, 1.8, 1.7999999985725792, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999987
  step_height: 0.20000000000000001
  step_duration: 543287.9819844506
  speed: 6.4422555183636875e-07
  max_abs_torque: 7464.9065497201145
  min_normal_force_mg: -28.422153299777023
  max_friction_ratio: 92.655928155886443
  swing_clearance_mid: 0.24577631010032644
  cost_of_transport: 23.273374663810177
  torque_cost: 4334385782906.9556
  zero_dynamics_eigenvalue: 0.48624868663825654
  impact_friction_ratio: 0.27952020894388069
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:42Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.33362e+12
  max_constraint_violation: 391566
  feasible: false
  evaluations: 733
  seconds: 0.24118
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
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
  constraint.periodicity: -1.49062
  constraint.eigenvalue: -0.413751
  constraint.phase_velocity: 391566
  constraint.torque_q31: 2332.38
  constraint.torque_q32: 780.438
  constraint.torque_q41: 364.321
  constraint.torque_q42: 14.9062
  constraint.normal_force: 26.6495
  constraint.friction+: 0.113173
  constraint.friction-: 34.661
  constraint.torso: -0.193655
  constraint.clearance: 0.200952
  constraint.corner_current_back: -4.93404
  constraint.corner_target_near: -3.44439
  constraint.clearance_mid: -3.91553
  constraint.swing_descent: -36.4575
  constraint.impact_friction+: -0.212341
  constraint.impact_friction-: -0.750743
  constraint.liftoff: -0.207806
