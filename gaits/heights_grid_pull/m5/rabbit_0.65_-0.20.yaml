format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30552744453681302
  theta_minus: 0.62875645108671296
bezier:
  degree: 5
  coefficients:
    q31: [-0.1011677276490992, -1.0948065762909209, 0.58618939641326628, 0.82322825760162088, 0.51781981750310202, 0.32496711119632488]
    q32: [0.32496711119632488, -0.75269274062465441, -0.22714803016925073, -0.36461174976320199, 0.094749306197968286, -0.1011677276490992]
    q41: [0.014679392123492962, 0.014813491892206321, 9.0658995135811833e-22, 0.46450126823255289, 0.87788116402234528, 1.0309775056796968]
    q42: [1.0309775056796968, 1.1051237131643383, 1.8, 1.7998919347357907, 0, 0.014679392123492962]
properties:
  dtheta_plus: 0.51641092876070316
  step_length: 0.65000000000000013
  step_height: -0.20000000000000001
  step_duration: 1.6304749981582758
  speed: 0.39865683358175752
  max_abs_torque: 80.396376070040191
  min_normal_force_mg: 0.93888577324569955
  max_friction_ratio: 0.45782074352391178
  swing_clearance_mid: 0.15048835613313227
  cost_of_transport: 0.3981368174371917
  torque_cost: 3935.6460438135205
  zero_dynamics_eigenvalue: 0.47613750271764116
  impact_friction_ratio: 0.28566963610460361
  liftoff_velocity: 0.31515392942401843
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3935.6
  max_constraint_violation: 8.68048e-06
  feasible: true
  evaluations: 1989
  seconds: 0.543467
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.2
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
  constraint.periodicity: -8.68048e-06
  constraint.eigenvalue: -0.423862
  constraint.phase_velocity: -0.338788
  constraint.torque_q31: -0.844669
  constraint.torque_q32: -0.994464
  constraint.torque_q41: -0.713674
  constraint.torque_q42: -0.986377
  constraint.normal_force: -0.739007
  constraint.friction+: -0.04018
  constraint.friction-: -0.336875
  constraint.torso: -0.151169
  constraint.contact_pull: 4.84277e-06
  constraint.reach: -0.4
  constraint.clearance: -5.91498e-07
  constraint.corner_previous_front: -1.98852e-06
  constraint.corner_current_front: -3.08899
  constraint.clearance_mid: -2.00977
  constraint.swing_descent: -5.8737
  constraint.touchdown_forward: -3.40229e-06
  constraint.impact_friction+: -0.755449
  constraint.impact_friction-: -0.206086
  constraint.liftoff: -0.176198
  constraint.speed_min: -0.329244
