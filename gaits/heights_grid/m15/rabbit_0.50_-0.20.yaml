format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11784718106913476
  theta_minus: 0.60052211483914153
bezier:
  degree: 5
  coefficients:
    q31: [-0.070528923195541326, 0.16115577328155264, -0.04321312063439068, 0.31304015126020174, 0.23123192665290596, 0.25446696838180732]
    q32: [0.25446696838180732, 0.14277507098187814, -0.77057506083217031, -0.44112259838609685, -0.39320166332129419, -0.070528923195541326]
    q41: [0.12274231789824767, -0.13969920727287666, 7.8379509883937902e-18, 0.23849117284798654, 0.65059931508946978, 0.90948912656010295]
    q42: [0.90948912656010295, 1.2525779316736099, 1.8, 1.8, 1.2134246273070421, 0.12274231789824767]
properties:
  dtheta_plus: 0.87791144219610284
  step_length: 0.49999999999999994
  step_height: -0.20000000000000001
  step_duration: 0.65742989288041931
  speed: 0.76053736742838607
  max_abs_torque: 37.68833296343135
  min_normal_force_mg: 0.19891515324594644
  max_friction_ratio: 0.30726471630431695
  swing_clearance_mid: 0.23577014489031972
  cost_of_transport: 0.29893587250790954
  torque_cost: 252.22509284674561
  zero_dynamics_eigenvalue: 0.24100328045959646
  impact_friction_ratio: 0.18559512728505789
  liftoff_velocity: 0.68113055638556141
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 252.224
  max_constraint_violation: 9.16407e-06
  feasible: true
  evaluations: 648
  seconds: 0.105019
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -7.5734e-06
  constraint.eigenvalue: -0.658997
  constraint.phase_velocity: -10.0088
  constraint.torque_q31: -0.993814
  constraint.torque_q32: -0.988353
  constraint.torque_q41: -0.989713
  constraint.torque_q42: -0.93687
  constraint.normal_force: 9.16407e-06
  constraint.friction+: -0.0845624
  constraint.friction-: -0.0773125
  constraint.torso: -0.818851
  constraint.reach: -0.4
  constraint.clearance: -8.04444e-08
  constraint.corner_previous_front: -0.018331
  constraint.corner_current_front: -3.95634
  constraint.clearance_mid: -3.7154
  constraint.swing_descent: -6.00876
  constraint.impact_friction+: -0.674084
  constraint.impact_friction-: -0.309126
  constraint.liftoff: -0.259174
  constraint.speed_min: -1.53514
