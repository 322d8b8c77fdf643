format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15377064681085914
  theta_minus: 0.73059328840464266
bezier:
  degree: 5
  coefficients:
    q31: [-0.11042719122745334, 0.11981795015635391, 0.19178874386075531, 0.39619155208347279, 0.54548703291427536, 0.68552336232692268]
    q32: [0.68552336232692268, 0.58808407210689273, -0.064133652286389481, -0.54438553385007793, -0.47252924951335179, -0.11042719122745334]
    q41: [0.12669429613154184, -0.022670258687516542, 0, 0, 0.16060512277001193, 0.30352105945379348]
    q42: [0.30352105945379348, 0.68246954694854711, 1.8, 1.7999999999999998, 1.3560017658984458, 0.12669429613154184]
properties:
  dtheta_plus: 1.361031838441696
  step_length: 0.65000000000000013
  step_height: -0.20000000000000001
  step_duration: 0.57845064299578519
  speed: 1.1236913777702142
  max_abs_torque: 41.635218722411835
  min_normal_force_mg: 0.19729600905155834
  max_friction_ratio: 0.41326665481770225
  swing_clearance_mid: 0.25470314768608315
  cost_of_transport: 0.19971158875456407
  torque_cost: 137.67000007712466
  zero_dynamics_eigenvalue: 0.30593153244042515
  impact_friction_ratio: 0.26788487789347232
  liftoff_velocity: 0.78679107171050522
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 137.67
  max_constraint_violation: 5.68433e-06
  feasible: true
  evaluations: 579
  seconds: 0.0935037
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -5.05498e-06
  constraint.eigenvalue: -0.594068
  constraint.phase_velocity: -30.0204
  constraint.torque_q31: -0.996102
  constraint.torque_q32: -0.996704
  constraint.torque_q41: -0.997388
  constraint.torque_q42: -0.922956
  constraint.normal_force: 5.68433e-06
  constraint.friction+: -0.0278835
  constraint.friction-: -0.14783
  constraint.torso: -0.822182
  constraint.reach: -0.4
  constraint.clearance: -2.19105e-07
  constraint.corner_previous_front: -0.0685921
  constraint.corner_current_front: -3.82359
  constraint.clearance_mid: -4.09406
  constraint.swing_descent: -4.39475
  constraint.impact_friction+: -0.741732
  constraint.impact_friction-: -0.22421
  constraint.liftoff: -0.268078
  constraint.speed_min: -2.74565
