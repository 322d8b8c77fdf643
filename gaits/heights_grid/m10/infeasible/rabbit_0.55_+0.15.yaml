format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43779530872223671
  theta_minus: 0.34650725097756696
bezier:
  degree: 5
  coefficients:
    q31: [-1.3293271838397791, -2.0913599289043843, -0.87818856478849583, 0.7026261507505529, 0.40125729282482164, -0.053887603208633061]
    q32: [-0.053887603208633061, -0.73528583499986166, 1.5, -1.5, -1.4999999999616165, -1.3293271838397791]
    q41: [1.2000012, 1.6185098837437044, 0, 0.91468799173370485, 4.5293974300364415e-11, 0.21772715813731505]
    q42: [0.21772715813731505, 0.5145807800665444, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.6234218527037364
  step_length: 0.54999999999999982
  step_height: 0.14999999999999999
  step_duration: 315029.3290239682
  speed: 1.7458691916210586e-06
  max_abs_torque: 143.88146367267188
  min_normal_force_mg: 0.76036230298083485
  max_friction_ratio: 0.46334465923645624
  swing_clearance_mid: 0.2336941222056482
  cost_of_transport: 1.0556291092664625
  torque_cost: 3426468359.1721497
  zero_dynamics_eigenvalue: 0.39143047948393356
  impact_friction_ratio: 0.14996639379321045
  liftoff_velocity: 0.072129133437757037
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 15824.4
  max_constraint_violation: 0.0492287
  feasible: false
  evaluations: 3419
  seconds: 0.611078
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
  settings.step_height: 0.15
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
  constraint.periodicity: -0.0492287
  constraint.eigenvalue: -0.50857
  constraint.phase_velocity: 0.00157602
  constraint.torque_q31: -0.337751
  constraint.torque_q32: -0.687847
  constraint.torque_q41: 0.000236304
  constraint.torque_q42: -0.95855
  constraint.normal_force: -0.548329
  constraint.friction+: -0.104979
  constraint.friction-: 0.000248717
  constraint.torso: 0.00329902
  constraint.reach: 4.80477e-07
  constraint.clearance: 0.00922608
  constraint.corner_current_back: -4.10421
  constraint.corner_target_near: -3.20558
  constraint.clearance_mid: -3.67388
  constraint.swing_descent: -16.7633
  constraint.impact_friction+: -0.346163
  constraint.impact_friction-: -0.642779
  constraint.liftoff: -0.0878549
  constraint.speed_min: -0.157144
