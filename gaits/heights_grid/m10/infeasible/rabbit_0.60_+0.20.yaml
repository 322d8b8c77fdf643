format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.56327693055485339
  theta_minus: 0.31543351563720151
bezier:
  degree: 5
  coefficients:
    q31: [-1.4409580018720836, -2.1403219838978487, -0.81936915241533936, 0.17969371501288722, -0.23516302130351519, -0.039465210514815274]
    q32: [-0.039465210514815274, 0.074718647245835795, 1.0462477362203337, -1.4999999970133286, -1.5, -1.4409580018720836]
    q41: [1.2000012, 1.4063025112839151, 0, 1.2964014448337653, 1.8, 0.15443650966957301]
    q42: [0.15443650966957301, -1.3407115405269268, 1.8, 1.7997230303402487, 1.6707361341703264, 1.2000012]
properties:
  dtheta_plus: 0.46090489893375192
  step_length: 0.59999999999999998
  step_height: 0.20000000000000001
  step_duration: 786446.23653618665
  speed: 7.6292564211716751e-07
  max_abs_torque: 122.25685377070295
  min_normal_force_mg: 0.83452180069679838
  max_friction_ratio: 0.6263270750733011
  swing_clearance_mid: 0.065772701816405654
  cost_of_transport: 1.3937097530760829
  torque_cost: 13670413775.442652
  zero_dynamics_eigenvalue: 0.53233153108751696
  impact_friction_ratio: 0.15959735795680088
  liftoff_velocity: 0.034070148413825017
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 28577.2
  max_constraint_violation: 0.340349
  feasible: false
  evaluations: 4448
  seconds: 0.790105
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.2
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
  constraint.periodicity: -0.340349
  constraint.eigenvalue: -0.367668
  constraint.phase_velocity: 0.000367548
  constraint.torque_q31: 0.184917
  constraint.torque_q32: -0.551235
  constraint.torque_q41: -0.0876994
  constraint.torque_q42: -0.93186
  constraint.normal_force: -0.0745034
  constraint.friction+: 0.139832
  constraint.friction-: 0.0450229
  constraint.torso: -7.16226e-07
  constraint.reach: 2.36389e-07
  constraint.clearance: 0.0783857
  constraint.corner_current_back: -1.2547
  constraint.corner_target_near: -1.77153
  constraint.clearance_mid: -0.315454
  constraint.swing_descent: -16.4111
  constraint.impact_friction+: -0.336148
  constraint.impact_friction-: -0.651354
  constraint.liftoff: -0.0806961
  constraint.speed_min: -0.264001
