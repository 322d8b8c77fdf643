format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4280061333615871
  theta_minus: 0.44375586447139942
bezier:
  degree: 5
  coefficients:
    q31: [-1.1790930568768943, -1.9310539058210359, -0.52408261672251832, 1.0405262057191211, 0.22162796860831624, 0.057475304490502699]
    q32: [0.057475304490502699, -0.52851297818641951, -0.4703958381226977, -0.85058320208492699, -1.5, -1.1790930568768943]
    q41: [0.7869270888115304, 1.2955007833760941, 0, 8.2718061255302767e-22, 1.272865526596599e-20, 0.057314361742709423]
    q42: [0.057314361742709423, 0.255322719727479, 1.8, 1.7300098341133399, 1.7977652160601025, 0.7869270888115304]
properties:
  dtheta_plus: 0.76394530835810659
  step_length: 0.64999999999999991
  step_height: 0.050000000000000003
  step_duration: 1.2786706712873133
  speed: 0.50834043088327552
  max_abs_torque: 57.645430228008706
  min_normal_force_mg: 0.48029360043748848
  max_friction_ratio: 0.49999998522240602
  swing_clearance_mid: 0.19603626085135128
  cost_of_transport: 0.34425651978851335
  torque_cost: 2157.9511290299361
  zero_dynamics_eigenvalue: 0.3475224761018057
  impact_friction_ratio: 0.16136556001540306
  liftoff_velocity: 0.21071804512690806
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:08Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2157.95
  max_constraint_violation: 1.75348e-06
  feasible: true
  evaluations: 6453
  seconds: 1.05025
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.05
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
  constraint.periodicity: -1.75348e-06
  constraint.eigenvalue: -0.552478
  constraint.phase_velocity: -4.02245
  constraint.torque_q31: -0.852309
  constraint.torque_q32: -0.992241
  constraint.torque_q41: -0.931924
  constraint.torque_q42: -0.994114
  constraint.normal_force: -0.280293
  constraint.friction+: 8.83797e-08
  constraint.friction-: -0.265304
  constraint.torso: 8.70148e-12
  constraint.reach: -0.4
  constraint.clearance: -2.56628e-12
  constraint.corner_current_back: -3.36593
  constraint.corner_target_near: -0.747915
  constraint.clearance_mid: -2.92073
  constraint.swing_descent: -12.7609
  constraint.impact_friction+: -0.65292
  constraint.impact_friction-: -0.33431
  constraint.liftoff: -0.159062
  constraint.speed_min: -0.694496
