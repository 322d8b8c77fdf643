format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.41810765266818528
  theta_minus: 0.41140433533907311
bezier:
  degree: 5
  coefficients:
    q31: [-1.2879758832148263, -2.0223683429716401, -0.51041683915956781, 0.60891821881501484, 0.33895978040793628, 0.0059867529754470405]
    q32: [0.0059867529754470405, -0.6017384543632065, 0.72784594196868424, -1.4797546183561823, -1.4954625248947075, -1.2879758832148263]
    q41: [1.0544902518225658, 1.4922071241186077, 1.252578922073736e-20, 4.7769680374937348e-23, 9.6004649844435775e-22, 0.12558895545653601]
    q42: [0.12558895545653601, 0.33950917783167467, 1.8, 0.58067919591049877, 1.8, 1.0544902518225658]
properties:
  dtheta_plus: 0.75673210787139877
  step_length: 0.59999999999999998
  step_height: 0.10000000000000001
  step_duration: 1.2661723736836277
  speed: 0.4738691290937288
  max_abs_torque: 93.967145208065361
  min_normal_force_mg: 0.62257985828806217
  max_friction_ratio: 0.41584651420055341
  swing_clearance_mid: 0.11655380860043035
  cost_of_transport: 0.53283186578289321
  torque_cost: 4314.6872956321458
  zero_dynamics_eigenvalue: 0.36034261785576133
  impact_friction_ratio: 0.038620150185025001
  liftoff_velocity: 0.13077986312777576
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:06Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4314.69
  max_constraint_violation: 2.33917e-06
  feasible: true
  evaluations: 3445
  seconds: 0.56212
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
  constraint.periodicity: -4.57877e-08
  constraint.eigenvalue: -0.539657
  constraint.phase_velocity: -2.06481
  constraint.torque_q31: -0.831793
  constraint.torque_q32: -0.847294
  constraint.torque_q41: -0.607563
  constraint.torque_q42: -0.97745
  constraint.normal_force: -0.42258
  constraint.friction+: -0.0731847
  constraint.friction-: -0.120149
  constraint.torso: 2.33917e-06
  constraint.reach: 7.14939e-11
  constraint.clearance: -1.81023e-08
  constraint.corner_current_back: -1.9746
  constraint.corner_target_near: -3.03211
  constraint.clearance_mid: -1.33108
  constraint.swing_descent: -15.2143
  constraint.impact_friction+: -0.461036
  constraint.impact_friction-: -0.538219
  constraint.liftoff: -0.12168
  constraint.speed_min: -0.579565
