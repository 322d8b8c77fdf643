format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.44245610771530669
  theta_minus: 0.3803219391330292
bezier:
  degree: 5
  coefficients:
    q31: [-1.2985719203916986, -1.7580080319363949, -1.037186001579226, 0.74010300209145896, -0.20633095451845809, -0.06415577273440376]
    q32: [-0.06415577273440376, -0.011681768141623347, 0.76155398836508614, -0.5897133408135008, -1.5, -1.2985719203916986]
    q41: [0.9611500371258187, 1.3873541163812124, 2.4418371682565377e-21, 0, 0.6033787486971729, 0.13787383550790086]
    q42: [0.13787383550790086, -0.44118178205769287, 1.8, 0.59320839864121977, 1.8, 0.9611500371258187]
properties:
  dtheta_plus: 0.86710235455737261
  step_length: 0.59999999999999987
  step_height: 0.10000000000000001
  step_duration: 1.3704812742011205
  speed: 0.4378024065668108
  max_abs_torque: 143.81268458813972
  min_normal_force_mg: 0.89495515869505571
  max_friction_ratio: 0.46215595839091989
  swing_clearance_mid: 0.17434759232296099
  cost_of_transport: 0.53775047763952777
  torque_cost: 7416.7793020195204
  zero_dynamics_eigenvalue: 0.47072833374471318
  impact_friction_ratio: 0.25242610329568765
  liftoff_velocity: 0.081389139461427701
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7416.78
  max_constraint_violation: 2.14809e-06
  feasible: true
  evaluations: 3740
  seconds: 0.604483
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: 2.32663e-07
  constraint.eigenvalue: -0.429272
  constraint.phase_velocity: -2.14235
  constraint.torque_q31: -0.75011
  constraint.torque_q32: -0.675941
  constraint.torque_q41: -0.0807966
  constraint.torque_q42: -0.934347
  constraint.normal_force: -0.694955
  constraint.friction+: -0.114152
  constraint.friction-: -0.0858138
  constraint.torso: 2.14809e-06
  constraint.reach: -0.4
  constraint.clearance: -3.34351e-08
  constraint.corner_current_back: -2.04153
  constraint.corner_target_near: -0.189319
  constraint.clearance_mid: -2.48695
  constraint.swing_descent: -10.4431
  constraint.impact_friction+: -0.729542
  constraint.impact_friction-: -0.240044
  constraint.liftoff: -0.0718
  constraint.speed_min: -0.459337
