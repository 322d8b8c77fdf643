format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16895403467608039
  theta_minus: 0.48933941289441285
bezier:
  degree: 5
  coefficients:
    q31: [-0.17872134129720965, 0.051271466710304248, 0.10625019480116187, 0.15150845063754484, 0.25947124603386224, 0.31217527012059054]
    q32: [0.31217527012059054, 0.20075676235653933, -0.27252710300057098, -0.82019177753822325, -0.51370606203490266, -0.17872134129720965]
    q41: [0.13339358186349851, -0.051820230727368022, 1.819050238087403e-17, 0, 0.21202600954084411, 0.46818725416888457]
    q42: [0.46818725416888457, 0.89622788923088681, 1.8, 1.8, 1.0719425294876916, 0.13339358186349851]
properties:
  dtheta_plus: 1.1024786776108988
  step_length: 0.5
  step_height: -0.10000000000000001
  step_duration: 0.615830679156121
  speed: 0.81191148301535587
  max_abs_torque: 20.627000241467542
  min_normal_force_mg: 0.19235711296416277
  max_friction_ratio: 0.46245736287793549
  swing_clearance_mid: 0.22627474917541762
  cost_of_transport: 0.15432515478307224
  torque_cost: 82.250075965761411
  zero_dynamics_eigenvalue: 0.37124175084308153
  impact_friction_ratio: 0.26848305445199777
  liftoff_velocity: 0.7789950788421558
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 82.2499
  max_constraint_violation: 6.06258e-06
  feasible: true
  evaluations: 494
  seconds: 0.0799498
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -4.1258e-06
  constraint.eigenvalue: -0.528758
  constraint.phase_velocity: -13.9883
  constraint.torque_q31: -0.997945
  constraint.torque_q32: -0.991972
  constraint.torque_q41: -0.998962
  constraint.torque_q42: -0.98109
  constraint.normal_force: 6.06258e-06
  constraint.friction+: -0.0075084
  constraint.friction-: -0.172046
  constraint.torso: -0.904689
  constraint.reach: -0.4
  constraint.clearance: 9.08409e-08
  constraint.corner_previous_front: -0.250466
  constraint.corner_current_front: -3.37465
  constraint.clearance_mid: -3.52549
  constraint.swing_descent: -4.25468
  constraint.impact_friction+: -0.742198
  constraint.impact_friction-: -0.223598
  constraint.liftoff: -0.356783
  constraint.speed_min: -1.70638
