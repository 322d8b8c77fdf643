format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1412361197382356
  theta_minus: 0.68994282118566597
bezier:
  degree: 5
  coefficients:
    q31: [-0.093322888088947606, 0.13346115692474436, 0.012569217678110461, 0.38325743093104897, 0.39998591974409281, 0.50090836134842553]
    q32: [0.50090836134842553, 0.39553164625393678, -0.4982141982037594, -0.50033547652908072, -0.46813467009165416, -0.093322888088947606]
    q41: [0.11119405160383196, -0.0739858299228313, 5.280315343371016e-17, 0.052369326867789404, 0.38779001107389444, 0.58508943457688867]
    q42: [0.58508943457688867, 0.94521743863414032, 1.8, 1.7999999999999996, 1.3388875507257338, 0.11119405160383196]
properties:
  dtheta_plus: 1.1692254265571056
  step_length: 0.59999999999999998
  step_height: -0.20000000000000001
  step_duration: 0.60287418328915976
  speed: 0.99523253214546559
  max_abs_torque: 43.52933518946152
  min_normal_force_mg: 0.19666367326259318
  max_friction_ratio: 0.36816197833339326
  swing_clearance_mid: 0.24371961432339764
  cost_of_transport: 0.25147651988621794
  torque_cost: 200.29128540230525
  zero_dynamics_eigenvalue: 0.2833182285028451
  impact_friction_ratio: 0.22079515987735943
  liftoff_velocity: 0.75149593531052472
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 200.291
  max_constraint_violation: 9.63744e-06
  feasible: true
  evaluations: 647
  seconds: 0.103497
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.2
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
  constraint.periodicity: -9.63744e-06
  constraint.eigenvalue: -0.616682
  constraint.phase_velocity: -20.2654
  constraint.torque_q31: -0.994923
  constraint.torque_q32: -0.987477
  constraint.torque_q41: -0.985062
  constraint.torque_q42: -0.915786
  constraint.normal_force: 8.01639e-06
  constraint.friction+: -0.0627494
  constraint.friction-: -0.121086
  constraint.torso: -0.827483
  constraint.reach: -0.4
  constraint.clearance: -3.54363e-07
  constraint.corner_previous_front: -0.00837462
  constraint.corner_current_front: -3.95257
  constraint.clearance_mid: -3.87439
  constraint.swing_descent: -4.7145
  constraint.impact_friction+: -0.703843
  constraint.impact_friction-: -0.272638
  constraint.liftoff: -0.261537
  constraint.speed_min: -2.31746
