format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.47808754131113995
  theta_minus: 0.05872194374481815
bezier:
  degree: 5
  coefficients:
    q31: [-1.325215682762388, -1.9066577392831949, -0.15696144721478136, 0.0020174198375599185, 0.13688225004288571, -0.3647438845831214]
    q32: [-0.3647438845831214, -1.0295779625269703, 1.4999999999998059, -0.6789590249826466, -1.4999999999999956, -1.325215682762388]
    q41: [1.2000012, 1.4450959846305151, 0, 2.3636908402790979e-14, 6.5577317881482244e-14, 0.35267657375338274]
    q42: [0.35267657375338274, 0.77447817142155895, 1.799999999999994, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999992
  step_height: 0.20000000000000001
  step_duration: 536809.48505595943
  speed: 6.5200040189959456e-07
  max_abs_torque: 67.982090153317245
  min_normal_force_mg: 0.29392725503206363
  max_friction_ratio: 0.47107171989865232
  swing_clearance_mid: 0.31829355142494281
  cost_of_transport: 1.180081809032228
  torque_cost: 3684431248.2438254
  zero_dynamics_eigenvalue: 0.45803867848029378
  impact_friction_ratio: 0.10824484749433527
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.77556e+09
  max_constraint_violation: 71.3743
  feasible: false
  evaluations: 247
  seconds: 0.0948626
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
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
  constraint.periodicity: -1.56882
  constraint.eigenvalue: -0.441961
  constraint.phase_velocity: 71.3743
  constraint.torque_q31: -0.876914
  constraint.torque_q32: -0.914356
  constraint.torque_q41: -0.454767
  constraint.torque_q42: -0.98592
  constraint.normal_force: -0.0990115
  constraint.friction+: -0.116785
  constraint.friction-: -0.0176574
  constraint.torso: -0.316054
  constraint.contact_pull: -0.299012
  constraint.reach: -0.4
  constraint.clearance: 0.260717
  constraint.corner_current_back: -4.76443
  constraint.corner_target_near: -0.827292
  constraint.clearance_mid: -5.36587
  constraint.swing_descent: -21.669
  constraint.touchdown_forward: -3.25277
  constraint.impact_friction+: -0.38948
  constraint.impact_friction-: -0.604712
  constraint.liftoff: -0.138343
  constraint.speed_min: 0.999998
