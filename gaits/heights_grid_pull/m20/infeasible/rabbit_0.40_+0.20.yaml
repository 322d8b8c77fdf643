format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.57438275968991914
  theta_minus: 0.018080137371677643
bezier:
  degree: 5
  coefficients:
    q31: [-1.3572098682509561, -2.2195612268088905, -0.72504156260760644, 0.1683713072110414, 0.18685198599834868, -0.38552971712548245]
    q32: [-0.38552971712548245, -1.2981421068557961, 1.4999991688268934, -1.5, -1.5, -1.3572098682509561]
    q41: [0.95926031919263499, 1.1514533572446326, 0, 1.7582289657774744e-05, 1.3344652430878806e-05, 0.20082581106488123]
    q42: [0.20082581106488123, 0.48335657780361962, 1.79999939037858, 1.7999964677998654, 1.7999946647768077, 0.95926031919263499]
properties:
  dtheta_plus: 0
  step_length: 0.40000000000000002
  step_height: 0.20000000000000001
  step_duration: 592462.89706159534
  speed: 6.7514776365550878e-07
  max_abs_torque: 228.17288403706837
  min_normal_force_mg: 0.10081273351075938
  max_friction_ratio: 7.3493119062351653
  swing_clearance_mid: 0.23649599744308583
  cost_of_transport: 2.423073997835433
  torque_cost: 21064428865.601227
  zero_dynamics_eigenvalue: 0.49654715803111377
  impact_friction_ratio: 0.090176747844230423
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.93251e+10
  max_constraint_violation: 448.995
  feasible: false
  evaluations: 1226
  seconds: 0.272815
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -1.47289
  constraint.eigenvalue: -0.403453
  constraint.phase_velocity: 448.995
  constraint.torque_q31: 1.29207
  constraint.torque_q32: -0.0295765
  constraint.torque_q41: -0.402718
  constraint.torque_q42: -0.96515
  constraint.normal_force: 0.0821345
  constraint.friction+: -0.485029
  constraint.friction-: 0.802845
  constraint.torso: 0.0780358
  constraint.contact_pull: -0.117866
  constraint.reach: -0.4
  constraint.clearance: 0.272911
  constraint.corner_current_back: -4.62465
  constraint.corner_target_near: -1.45745
  constraint.clearance_mid: -3.72992
  constraint.swing_descent: -21.0006
  constraint.touchdown_forward: -0.672099
  constraint.impact_friction+: -0.587792
  constraint.impact_friction-: -0.408167
  constraint.liftoff: -0.183707
  constraint.speed_min: 0.999997
