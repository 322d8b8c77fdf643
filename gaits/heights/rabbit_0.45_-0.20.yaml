format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10182803848221045
  theta_minus: 0.55637127440771483
bezier:
  degree: 5
  coefficients:
    q31: [-0.0040768330864333902, 0.21371694738495017, 0.18343228707973713, 0.3880108803607793, 0.24475159594514884, 0.2261711079636394]
    q32: [0.2261711079636394, 0.13846334414686379, -0.39599507914212329, -0.26789603728897632, -0.24788987326775691, -0.0040768330864333902]
    q41: [0.16194378750614075, -0.11488934893762376, 0, 0.33628416237873343, 0.75600627485360572, 1.0178465311858458]
    q42: [1.0178465311858458, 1.2915123697070334, 1.8, 1.8, 1.1216109920416024, 0.16194378750614075]
properties:
  dtheta_plus: 0.82354576453235773
  step_length: 0.44999999999999996
  step_height: -0.20000000000000001
  step_duration: 0.64085442168559192
  speed: 0.70218755582024117
  max_abs_torque: 30.587646760743748
  min_normal_force_mg: 0.1991727602404636
  max_friction_ratio: 0.27070763231833989
  swing_clearance_mid: 0.24465327935147829
  cost_of_transport: 0.27767448016815371
  torque_cost: 227.75929947246479
  zero_dynamics_eigenvalue: 0.23570906496172614
  impact_friction_ratio: 0.2040862215991589
  liftoff_velocity: 0.63985935380462278
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 227.759
  max_constraint_violation: 2.47476e-06
  feasible: true
  evaluations: 614
  seconds: 0.0978286
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: 8.22221e-07
  constraint.eigenvalue: -0.664291
  constraint.phase_velocity: -10.0506
  constraint.torque_q31: -0.994959
  constraint.torque_q32: -0.995469
  constraint.torque_q41: -0.991196
  constraint.torque_q42: -0.958418
  constraint.normal_force: 2.47476e-06
  constraint.friction+: -0.106452
  constraint.friction-: -0.11722
  constraint.clearance: 3.09134e-07
  constraint.corner_previous_front: -0.0814974
  constraint.corner_current_front: -3.51043
  constraint.clearance_mid: -3.89307
  constraint.swing_descent: -6.99331
  constraint.impact_friction+: -0.787846
  constraint.impact_friction-: -0.387918
  constraint.liftoff: -0.260061
