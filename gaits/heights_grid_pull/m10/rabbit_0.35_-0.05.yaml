format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19785038906125085
  theta_minus: 0.25796502599824089
bezier:
  degree: 5
  coefficients:
    q31: [-0.23866637890379991, -0.051082561086946116, -0.091862994167138112, 0.22034537366343687, -0.096269695574831907, -0.036520624027775429]
    q32: [-0.036520624027775429, -0.0039980763256979995, -0.39354316299117359, -1.006317418495406, -0.54038829616051831, -0.23866637890379991]
    q41: [0.14932828387360164, 0.003371498355164676, 1.5772388752585513e-16, 9.1361291328204055e-17, 0.50199935848874033, 0.65666760424053605]
    q42: [0.65666760424053605, 0.79183322258757272, 1.0076455337867889, 1.8, 0.49804424128942748, 0.14932828387360164]
properties:
  dtheta_plus: 0.77405629976005164
  step_length: 0.34999999999999998
  step_height: -0.050000000000000003
  step_duration: 1.1666664990560573
  speed: 0.30000004309987716
  max_abs_torque: 42.815995778091057
  min_normal_force_mg: 0.9766637548091498
  max_friction_ratio: 0.37530803915704797
  swing_clearance_mid: 0.11742924032998719
  cost_of_transport: 0.28248434249382348
  torque_cost: 1237.5029765918875
  zero_dynamics_eigenvalue: 0.56225755373317532
  impact_friction_ratio: 0.12671023868656783
  liftoff_velocity: 0.4265280569098775
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1237.5
  max_constraint_violation: 4.07654e-06
  feasible: true
  evaluations: 833
  seconds: 0.208022
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.05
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
  constraint.periodicity: -2.25349e-06
  constraint.eigenvalue: -0.337742
  constraint.phase_velocity: -0.00299071
  constraint.torque_q31: -0.922564
  constraint.torque_q32: -0.981275
  constraint.torque_q41: -0.918777
  constraint.torque_q42: -0.990198
  constraint.normal_force: -0.776847
  constraint.friction+: -0.150471
  constraint.friction-: -0.412061
  constraint.torso: -0.936711
  constraint.contact_pull: 4.07654e-06
  constraint.reach: -0.4
  constraint.clearance: -2.84287e-10
  constraint.corner_previous_front: 3.89468e-09
  constraint.corner_current_front: -1.94317
  constraint.clearance_mid: -1.34858
  constraint.swing_descent: -5.56789
  constraint.touchdown_forward: -2.10504e-10
  constraint.impact_friction+: -0.621739
  constraint.impact_friction-: -0.370329
  constraint.liftoff: -0.349908
  constraint.speed_min: -1.51481e-05
