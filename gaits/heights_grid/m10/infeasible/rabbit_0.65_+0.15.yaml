format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.56445530029959867
  theta_minus: 0.3429433180674763
bezier:
  degree: 5
  coefficients:
    q31: [-1.4563848604120064, -2.1302446392361389, -0.22361608386805112, -0.13249468487071597, -0.49317470040722639, -0.13174285744399034]
    q32: [-0.13174285744399034, 0.18225290656920184, 0.52540226992315131, -1.5, -1.5, -1.4563848604120064]
    q41: [0.94186000143646986, 1.4084736107391418, 0, 0, 1.2989705540371534, 0.1073732322345875]
    q42: [0.1073732322345875, -1.3930811614089604, 1.8, 1.8, 1.8, 0.94186000143646986]
properties:
  dtheta_plus: 0.49442326853887386
  step_length: 0.65000000000000024
  step_height: 0.14999999999999999
  step_duration: 783387.88132973516
  speed: 8.2972945521786703e-07
  max_abs_torque: 70.9341190928332
  min_normal_force_mg: 0.77603886855312487
  max_friction_ratio: 0.34407103457180499
  swing_clearance_mid: 0.14515742151978472
  cost_of_transport: 0.54254423407788299
  torque_cost: 2519117341.3282251
  zero_dynamics_eigenvalue: 0.46484754459045652
  impact_friction_ratio: 0.41419173149917776
  liftoff_velocity: 0.046979808514250557
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6.80695e+08
  max_constraint_violation: 9.84423
  feasible: false
  evaluations: 1091
  seconds: 0.205091
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.65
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
  constraint.periodicity: -0.381818
  constraint.eigenvalue: -0.435152
  constraint.phase_velocity: 9.84423
  constraint.torque_q31: -0.370627
  constraint.torque_q32: -0.955184
  constraint.torque_q41: -0.742547
  constraint.torque_q42: -0.979715
  constraint.normal_force: -0.109319
  constraint.friction+: -0.309341
  constraint.friction-: 2.19878e-05
  constraint.torso: 0.00194482
  constraint.reach: -0.4
  constraint.clearance: 0.0933526
  constraint.corner_current_back: -3.29575
  constraint.corner_target_near: 0.0824499
  constraint.clearance_mid: -1.90315
  constraint.swing_descent: -8.24812
  constraint.impact_friction+: -0.84461
  constraint.impact_friction-: -0.0792771
  constraint.liftoff: -0.0736103
  constraint.speed_min: 0.999993
