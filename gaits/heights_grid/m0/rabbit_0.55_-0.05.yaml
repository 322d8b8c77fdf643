format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25604420965544172
  theta_minus: 0.45082513336563484
bezier:
  degree: 5
  coefficients:
    q31: [-0.39924406718534622, -0.22620323623175476, -0.0355793857789755, 0.1586873460253525, 0.23320620707528561, 0.38552573714981042]
    q32: [0.38552573714981042, 0.37981034800621244, 0.012954952076343599, -0.70485303449151471, -0.72932974867551936, -0.39924406718534622]
    q41: [0.20516610332569038, 0.085534481750340619, 6.8725275490008739e-17, 0, 0, 0.049365180697530264]
    q42: [0.049365180697530264, 0.22323591399073028, 1.4470958805738499, 1.8, 1.1811385317775001, 0.20516610332569038]
properties:
  dtheta_plus: 1.1816493392368992
  step_length: 0.54999999999999993
  step_height: -0.050000000000000003
  step_duration: 0.76604875373335979
  speed: 0.717969969038602
  max_abs_torque: 14.87894241085549
  min_normal_force_mg: 0.5362531564901778
  max_friction_ratio: 0.50001308855358617
  swing_clearance_mid: 0.19624955809463906
  cost_of_transport: 0.1205528228686284
  torque_cost: 102.49100881775128
  zero_dynamics_eigenvalue: 0.49633733826964144
  impact_friction_ratio: 0.4430675235745728
  liftoff_velocity: 0.6092270039400689
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 102.491
  max_constraint_violation: 7.0173e-06
  feasible: true
  evaluations: 664
  seconds: 0.106868
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.05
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
  constraint.periodicity: 8.12446e-07
  constraint.eigenvalue: -0.403663
  constraint.phase_velocity: -9.62751
  constraint.torque_q31: -0.99396
  constraint.torque_q32: -0.996263
  constraint.torque_q41: -0.999123
  constraint.torque_q42: -0.990161
  constraint.normal_force: -0.336253
  constraint.friction+: 7.0173e-06
  constraint.friction-: -0.256131
  constraint.torso: -0.9078
  constraint.reach: -0.4
  constraint.clearance: 1.14123e-06
  constraint.corner_previous_front: -0.708918
  constraint.corner_current_front: -2.71968
  constraint.clearance_mid: -2.92499
  constraint.swing_descent: -2.4923
  constraint.impact_friction+: -0.862226
  constraint.impact_friction-: -0.0520521
  constraint.liftoff: -0.321376
  constraint.speed_min: -1.39323
