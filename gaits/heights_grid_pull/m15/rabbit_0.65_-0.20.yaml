format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28614933181613794
  theta_minus: 0.64191790845988961
bezier:
  degree: 5
  coefficients:
    q31: [-0.09572776827056273, -0.6970999610559927, 0.24142812688596835, 0.69803346937354027, 0.42891632554558196, 0.35403722222836137]
    q32: [0.35403722222836137, -0.38367703443424889, -0.56313648797742089, -0.52602738181898501, -0.025676884780790919, -0.09572776827056273]
    q41: [0.0093821834649077344, -0.0262795339141828, 7.1006010962164449e-20, 0.36395898445247865, 0.80977062343449635, 0.9659866830191145]
    q42: [0.9659866830191145, 1.0968003633774217, 1.8, 1.7945732658928695, 8.1214619132957012e-19, 0.0093821834649077344]
properties:
  dtheta_plus: 0.56272562143875204
  step_length: 0.65000000000000013
  step_height: -0.20000000000000001
  step_duration: 1.6844429597328827
  speed: 0.38588424514124031
  max_abs_torque: 92.529979083086531
  min_normal_force_mg: 1.1122031659027007
  max_friction_ratio: 0.49999927361657326
  swing_clearance_mid: 0.15048748606539486
  cost_of_transport: 0.39297842243582953
  torque_cost: 4455.840296417141
  zero_dynamics_eigenvalue: 0.42137036599017291
  impact_friction_ratio: 0.27228784279966306
  liftoff_velocity: 0.35668257689564431
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4455.82
  max_constraint_violation: 8.5923e-06
  feasible: true
  evaluations: 1938
  seconds: 0.469619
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
  constraint.periodicity: -8.5923e-06
  constraint.eigenvalue: -0.47863
  constraint.phase_velocity: -0.000342021
  constraint.torque_q31: -0.793605
  constraint.torque_q32: -0.992516
  constraint.torque_q41: -0.619634
  constraint.torque_q42: -0.978679
  constraint.normal_force: -0.912609
  constraint.friction+: -7.19274e-07
  constraint.friction-: -0.405026
  constraint.torso: -0.395465
  constraint.contact_pull: 5.10176e-06
  constraint.reach: -0.4
  constraint.clearance: -5.48675e-07
  constraint.corner_previous_front: -1.84766e-06
  constraint.corner_current_front: -3.09912
  constraint.clearance_mid: -2.00975
  constraint.swing_descent: -5.91697
  constraint.touchdown_forward: -0.100428
  constraint.impact_friction+: -0.745158
  constraint.impact_friction-: -0.219713
  constraint.liftoff: -0.184965
  constraint.speed_min: -0.286505
