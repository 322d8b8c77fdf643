format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10761725871159011
  theta_minus: 0.45468002257472223
bezier:
  degree: 5
  coefficients:
    q31: [-0.044059114828938151, 0.1708233142339744, 0.10399948128664407, 0.27202746058971555, 0.16088123646687169, 0.13223034968255407]
    q32: [0.13223034968255407, 0.047985813756687826, -0.51485361271309482, -0.45929589195510645, -0.28091667405042414, -0.044059114828938151]
    q41: [0.15426328500866326, -0.076961463433775218, 9.1855693871604549e-18, 0.23639382080855514, 0.64618583420348419, 0.92627891855830347]
    q42: [0.92627891855830347, 1.2400352409773321, 1.8, 1.8, 0.97746421666099537, 0.15426328500866326]
properties:
  dtheta_plus: 0.82502754545078594
  step_length: 0.39999999999999991
  step_height: -0.14999999999999999
  step_duration: 0.61213875784378768
  speed: 0.65344661626878442
  max_abs_torque: 16.220643894092536
  min_normal_force_mg: 0.19804035314452853
  max_friction_ratio: 0.26751819286905115
  swing_clearance_mid: 0.22948781169548058
  cost_of_transport: 0.22765691570144753
  torque_cost: 151.58362971401715
  zero_dynamics_eigenvalue: 0.28007786470728574
  impact_friction_ratio: 0.20399442208663088
  liftoff_velocity: 0.69011575835203265
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 151.583
  max_constraint_violation: 9.32798e-06
  feasible: true
  evaluations: 647
  seconds: 0.105557
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.15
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
  constraint.periodicity: -9.32798e-06
  constraint.eigenvalue: -0.619922
  constraint.phase_velocity: -8.43791
  constraint.torque_q31: -0.997572
  constraint.torque_q32: -0.992406
  constraint.torque_q41: -0.992458
  constraint.torque_q42: -0.988306
  constraint.normal_force: 2.91168e-06
  constraint.friction+: -0.0600447
  constraint.friction-: -0.117396
  constraint.torso: -0.764483
  constraint.reach: -0.4
  constraint.clearance: -2.04904e-07
  constraint.corner_previous_front: -0.139419
  constraint.corner_current_front: -3.26488
  constraint.clearance_mid: -3.58976
  constraint.swing_descent: -7.06192
  constraint.impact_friction+: -0.689788
  constraint.impact_friction-: -0.290032
  constraint.liftoff: -0.331717
  constraint.speed_min: -1.17817
