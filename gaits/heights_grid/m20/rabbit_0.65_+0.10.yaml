format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.5063134324067744
  theta_minus: 0.37912436536968447
bezier:
  degree: 5
  coefficients:
    q31: [-1.3759229024599084, -1.6694737798872876, -1.0186764466069678, 0.27135525327900539, -0.71752697031652202, -0.1639043996430124]
    q32: [-0.1639043996430124, 0.38093715349507828, 0.52147410560145546, -1.5, -1.4999999999999998, -1.3759229024599084]
    q41: [0.82958766716763854, 1.2937076627876887, 0, 3.1444811735527258e-16, 1.2281288739635408, 0.17642625708676415]
    q42: [0.17642625708676415, -1.0362639248600463, 1.8, 1.8, 1.1850574051398093, 0.82958766716763854]
properties:
  dtheta_plus: 1.163989085613927
  step_length: 0.65000000000000013
  step_height: 0.10000000000000001
  step_duration: 1.1907197878776965
  speed: 0.54588829934416461
  max_abs_torque: 142.13971451089853
  min_normal_force_mg: 0.20000004689792
  max_friction_ratio: 0.50000004361393258
  swing_clearance_mid: 0.17870879788392682
  cost_of_transport: 0.67176463092996863
  torque_cost: 8127.358800571511
  zero_dynamics_eigenvalue: 0.59727130091113223
  impact_friction_ratio: 0.34784049357348029
  liftoff_velocity: 0.065554843280017511
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8127.36
  max_constraint_violation: 1.41632e-06
  feasible: true
  evaluations: 1210
  seconds: 0.2029
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -7.59033e-07
  constraint.eigenvalue: -0.302729
  constraint.phase_velocity: -4.39945
  constraint.torque_q31: -0.56473
  constraint.torque_q32: -0.686477
  constraint.torque_q41: -0.102056
  constraint.torque_q42: -0.87543
  constraint.normal_force: 1.41632e-06
  constraint.friction+: -0.189561
  constraint.friction-: 7.17915e-07
  constraint.torso: -6.65699e-08
  constraint.reach: -0.4
  constraint.clearance: 4.80282e-08
  constraint.corner_current_back: -2.66795
  constraint.corner_target_near: 1.04802e-07
  constraint.clearance_mid: -2.57418
  constraint.swing_descent: -4.75293
  constraint.impact_friction+: -0.800779
  constraint.impact_friction-: -0.143714
  constraint.liftoff: -0.0480099
  constraint.speed_min: -0.81964
