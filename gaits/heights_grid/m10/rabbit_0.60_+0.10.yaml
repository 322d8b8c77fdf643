format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.44940293713273799
  theta_minus: 0.37072873245184379
bezier:
  degree: 5
  coefficients:
    q31: [-1.3218264334086627, -1.6828354741234948, -0.93335776845955609, 0.32617994363866565, -0.5251560276539502, -0.099141503840988687]
    q32: [-0.099141503840988687, 0.29018876285874834, 0.4433988416317432, -1.4999999999999987, -1.5, -1.3218264334086627]
    q41: [0.92898306013020737, 1.2647858368858149, 2.7772313410183131e-16, 0, 1.137603641955971, 0.12387654016402277]
    q42: [0.12387654016402277, -1.0547151618474977, 1.8, 1.8, 1.8, 0.92898306013020737]
properties:
  dtheta_plus: 0.98425107286753966
  step_length: 0.59999999999999998
  step_height: 0.10000000000000001
  step_duration: 1.2203495322826163
  speed: 0.49166241648630232
  max_abs_torque: 125.46938086343319
  min_normal_force_mg: 0.19999999143322073
  max_friction_ratio: 0.43153644569776328
  swing_clearance_mid: 0.19285393467281617
  cost_of_transport: 0.57578849767753726
  torque_cost: 5769.3126053126343
  zero_dynamics_eigenvalue: 0.53569257772295575
  impact_friction_ratio: 0.36142628730996312
  liftoff_velocity: 0.090225433871557514
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:06Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5769.31
  max_constraint_violation: 2.09786e-06
  feasible: true
  evaluations: 1821
  seconds: 0.300377
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -1.86361e-06
  constraint.eigenvalue: -0.364307
  constraint.phase_velocity: -3.03172
  constraint.torque_q31: -0.753328
  constraint.torque_q32: -0.790301
  constraint.torque_q41: -0.300327
  constraint.torque_q42: -0.919947
  constraint.normal_force: 2.09786e-06
  constraint.friction+: -0.179029
  constraint.friction-: -0.0209694
  constraint.torso: -2.42948e-09
  constraint.reach: -0.4
  constraint.clearance: -1.26712e-09
  constraint.corner_current_back: -3.55663
  constraint.corner_target_near: 7.73331e-10
  constraint.clearance_mid: -2.85708
  constraint.swing_descent: -8.80098
  constraint.impact_friction+: -0.810136
  constraint.impact_friction-: -0.130323
  constraint.liftoff: -0.0770397
  constraint.speed_min: -0.638903
