format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12151187306495818
  theta_minus: 0.50288957329228834
bezier:
  degree: 5
  coefficients:
    q31: [-0.076809211741353189, 0.13934557109162429, 0.057757644561996634, 0.29977050629594565, 0.20611728816917521, 0.20416442921911565]
    q32: [0.20416442921911565, 0.10922327263087418, -0.53253048335373643, -0.49833132869926461, -0.34302768004224138, -0.076809211741353189]
    q41: [0.13772107068271405, -0.076333545929408275, 0, 0.1345707591185682, 0.55292337793248625, 0.82457668147626939]
    q42: [0.82457668147626939, 1.1658134874722514, 1.8, 1.8, 1.0377948824885233, 0.13772107068271405]
properties:
  dtheta_plus: 0.91541130372508883
  step_length: 0.45000000000000012
  step_height: -0.14999999999999999
  step_duration: 0.61392696226592092
  speed: 0.73298621441728395
  max_abs_torque: 21.543676329240036
  min_normal_force_mg: 0.19613327714526954
  max_friction_ratio: 0.32405351998762993
  swing_clearance_mid: 0.23191954877794374
  cost_of_transport: 0.21648271427790255
  torque_cost: 148.67255326826961
  zero_dynamics_eigenvalue: 0.29351093323267086
  impact_friction_ratio: 0.21501684930998108
  liftoff_velocity: 0.71947189942338508
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 148.672
  max_constraint_violation: 7.82476e-06
  feasible: true
  evaluations: 664
  seconds: 0.170404
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -7.82476e-06
  constraint.eigenvalue: -0.606489
  constraint.phase_velocity: -10.7543
  constraint.torque_q31: -0.997383
  constraint.torque_q32: -0.991561
  constraint.torque_q41: -0.985982
  constraint.torque_q42: -0.979372
  constraint.normal_force: 3.56595e-06
  constraint.friction+: -0.0587175
  constraint.friction-: -0.12213
  constraint.torso: -0.810728
  constraint.clearance: -1.29883e-07
  constraint.corner_previous_front: -0.106426
  constraint.corner_current_front: -3.45395
  constraint.clearance_mid: -3.63839
  constraint.swing_descent: -6.06297
  constraint.impact_friction+: -0.69904
  constraint.impact_friction-: -0.278615
  constraint.liftoff: -0.321683
  constraint.speed_min: -1.4433
