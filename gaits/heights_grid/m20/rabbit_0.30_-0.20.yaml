format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.028354258794835496
  theta_minus: 0.43347941813776919
bezier:
  degree: 5
  coefficients:
    q31: [0.13477562332521037, 0.28089762841953647, 0.17757790572879792, 0.47917910599330077, 0.21376078174387297, 0.031198330353360837]
    q32: [0.031198330353360837, -0.11085286263843658, -0.47550100181736821, 0.03250384147333412, 0.052683375072216279, 0.13477562332521037]
    q41: [0.069178060191091309, -0.16004820053513058, 0, 0.28360659268753685, 0.82537147710475001, 1.2]
    q42: [1.2, 1.526738311250726, 1.8, 1.6312279694314942, 0.88385809414493921, 0.069178060191091309]
properties:
  dtheta_plus: 0.62021432132128773
  step_length: 0.30000000000000004
  step_height: -0.20000000000000001
  step_duration: 0.49077052392279247
  speed: 0.61128365575434551
  max_abs_torque: 21.465625346132235
  min_normal_force_mg: 0.19990157494083188
  max_friction_ratio: 0.46478550484805004
  swing_clearance_mid: 0.23651657169861043
  cost_of_transport: 0.51150179643234384
  torque_cost: 545.22270879352823
  zero_dynamics_eigenvalue: 0.30682472947956474
  impact_friction_ratio: 0.095350030385153967
  liftoff_velocity: 0.638057254725792
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, height -0.2 m, degree 5, started from gaits/heights_grid/m15/rabbit_0.30_-0.20.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 545.221
  max_constraint_violation: 8.61568e-06
  feasible: true
  evaluations: 444
  seconds: 0.073943
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.2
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
  constraint.periodicity: -3.20834e-06
  constraint.eigenvalue: -0.593175
  constraint.phase_velocity: -7.59349
  constraint.torque_q31: -0.985492
  constraint.torque_q32: -0.97993
  constraint.torque_q41: -0.982432
  constraint.torque_q42: -0.981259
  constraint.normal_force: 8.61568e-06
  constraint.friction+: -0.116178
  constraint.friction-: -0.00704176
  constraint.torso: -0.563233
  constraint.reach: -0.4
  constraint.clearance: -1.01439e-06
  constraint.corner_previous_front: -0.188623
  constraint.corner_current_front: -1.45344
  constraint.clearance_mid: -3.73033
  constraint.swing_descent: -10.723
  constraint.impact_friction+: -0.592662
  constraint.impact_friction-: -0.402823
  constraint.liftoff: -0.370938
  constraint.speed_min: -1.03762
