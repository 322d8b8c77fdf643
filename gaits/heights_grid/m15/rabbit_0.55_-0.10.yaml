format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19319899688670794
  theta_minus: 0.52595300004333057
bezier:
  degree: 5
  coefficients:
    q31: [-0.2055821255077343, 0.032509196333722012, 0.10540172265038969, 0.11848534432747666, 0.32532601066964034, 0.42265129174982236]
    q32: [0.42265129174982236, 0.30038110980593224, -0.20218526903529499, -0.88390820994890362, -0.59716359504869387, -0.2055821255077343]
    q41: [0.13091100261375901, -0.052497610412415019, 0, 0, 0.084817834159794089, 0.31274816195872268]
    q42: [0.31274816195872268, 0.77309215658000019, 1.8, 1.8, 1.1793240582353266, 0.13091100261375901]
properties:
  dtheta_plus: 1.1816090371863344
  step_length: 0.55000000000000004
  step_height: -0.10000000000000001
  step_duration: 0.63977294265630746
  speed: 0.85967999477506141
  max_abs_torque: 25.155271233189023
  min_normal_force_mg: 0.1999999739297677
  max_friction_ratio: 0.50004701900945525
  swing_clearance_mid: 0.22854289209422721
  cost_of_transport: 0.16220892861346345
  torque_cost: 92.186606470792071
  zero_dynamics_eigenvalue: 0.38223524666912401
  impact_friction_ratio: 0.28851607968037979
  liftoff_velocity: 0.76689072198998265
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 92.1866
  max_constraint_violation: 9.41585e-06
  feasible: true
  evaluations: 477
  seconds: 0.0770482
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.1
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
  constraint.periodicity: 5.85501e-07
  constraint.eigenvalue: -0.517765
  constraint.phase_velocity: -15.3645
  constraint.torque_q31: -0.996952
  constraint.torque_q32: -0.995778
  constraint.torque_q41: -0.999353
  constraint.torque_q42: -0.971876
  constraint.normal_force: -2.59705e-07
  constraint.friction+: 9.41585e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.911546
  constraint.reach: -0.4
  constraint.clearance: 8.22244e-07
  constraint.corner_previous_front: -0.259545
  constraint.corner_current_front: -3.47814
  constraint.clearance_mid: -3.57086
  constraint.swing_descent: -3.56053
  constraint.impact_friction+: -0.757614
  constraint.impact_friction-: -0.203196
  constraint.liftoff: -0.332546
  constraint.speed_min: -1.8656
