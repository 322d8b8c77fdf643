format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11839431265482352
  theta_minus: 0.27015259370364542
bezier:
  degree: 5
  coefficients:
    q31: [-0.13705956327049124, 0.046361972519327471, 0.058310343161137125, 0.033117796350562959, 0.097174196007681207, 0.043813007645382665]
    q32: [0.043813007645382665, -0.11880343947763465, -0.38564961149623717, -0.80363804443883224, -0.41554335661620062, -0.13705956327049124]
    q41: [0.12714711626644451, -0.072819911140397708, 0, 0, 0.21638222988683323, 0.5424957871516346]
    q42: [0.5424957871516346, 1.0046581098517062, 1.4490531102997153, 1.6624878265207785, 0.88327825923787018, 0.12714711626644451]
properties:
  dtheta_plus: 0.73455958566478541
  step_length: 0.29999999999999993
  step_height: -0.050000000000000003
  step_duration: 0.56209428106801773
  speed: 0.53371829265008597
  max_abs_torque: 14.059777775471375
  min_normal_force_mg: 0.18528436396225217
  max_friction_ratio: 0.29376431156067057
  swing_clearance_mid: 0.16959404711321613
  cost_of_transport: 0.17538181025838226
  torque_cost: 91.074155407979433
  zero_dynamics_eigenvalue: 0.48355084213255112
  impact_friction_ratio: 0.1861241940123311
  liftoff_velocity: 0.69017566484883108
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, height -0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 91.0742
  max_constraint_violation: 7.63831e-06
  feasible: true
  evaluations: 5083
  seconds: 0.812734
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.05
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
  constraint.periodicity: 3.0399e-07
  constraint.eigenvalue: -0.416449
  constraint.phase_velocity: -5.60458
  constraint.torque_q31: -0.996615
  constraint.torque_q32: -0.991214
  constraint.torque_q41: -0.997719
  constraint.torque_q42: -0.994693
  constraint.normal_force: 7.63831e-06
  constraint.friction+: -0.0485606
  constraint.friction-: -0.131631
  constraint.torso: -0.924213
  constraint.reach: -0.4
  constraint.clearance: 2.27876e-07
  constraint.corner_previous_front: -0.397481
  constraint.corner_current_front: -2.29222
  constraint.clearance_mid: -2.39188
  constraint.swing_descent: -6.2502
  constraint.impact_friction+: -0.67454
  constraint.impact_friction-: -0.308576
  constraint.liftoff: -0.522743
  constraint.speed_min: -0.77906
