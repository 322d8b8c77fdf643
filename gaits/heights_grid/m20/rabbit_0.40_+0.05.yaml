format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.31001815238639996
  theta_minus: 0.20948813868464733
bezier:
  degree: 5
  coefficients:
    q31: [-0.90151873106431601, -0.96184317717137813, -0.35333242193107273, 0.26944348745824764, -0.19015517282047081, -0.164616129929883]
    q32: [-0.164616129929883, -0.38444694446449867, -0.03755166779203057, -1.0266419340924173, -1.499999999999982, -0.90151873106431601]
    q41: [0.57505479317706265, 0.55227328400327125, 1.2609715958303725e-16, 0, 0, 0.14026217305029123]
    q42: [0.14026217305029123, 0.40410036058338317, 1.799999999999933, 1.8, 1.8, 0.57505479317706265]
properties:
  dtheta_plus: 0.62756231557493214
  step_length: 0.40000000000000013
  step_height: 0.050000000000000003
  step_duration: 1.2690416617708051
  speed: 0.3151984777567074
  max_abs_torque: 62.539853898827154
  min_normal_force_mg: 1.067496039726977
  max_friction_ratio: 0.31848041031795499
  swing_clearance_mid: 0.22443987122397088
  cost_of_transport: 0.42034565514614525
  torque_cost: 2837.6732710190722
  zero_dynamics_eigenvalue: 0.59717045058349938
  impact_friction_ratio: 0.18131174808196332
  liftoff_velocity: 0.29334463142703254
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2837.67
  max_constraint_violation: 2.65387e-06
  feasible: true
  evaluations: 2299
  seconds: 0.373074
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.65387e-06
  constraint.eigenvalue: -0.30283
  constraint.phase_velocity: -0.246205
  constraint.torque_q31: -0.826494
  constraint.torque_q32: -0.9313
  constraint.torque_q41: -0.865418
  constraint.torque_q42: -0.974801
  constraint.normal_force: -0.867494
  constraint.friction+: -0.193771
  constraint.friction-: -0.488358
  constraint.torso: -0.40947
  constraint.reach: -0.4
  constraint.clearance: -5.49222e-09
  constraint.corner_current_back: -4.34171
  constraint.corner_target_near: -0.234266
  constraint.clearance_mid: -3.4888
  constraint.swing_descent: -13.6356
  constraint.impact_friction+: -0.670382
  constraint.impact_friction-: -0.313576
  constraint.liftoff: -0.296195
  constraint.speed_min: -0.0506878
