format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25162709099652708
  theta_minus: 0.35604245758119563
bezier:
  degree: 5
  coefficients:
    q31: [-0.17976532491660524, -0.22974969095980727, -0.31904745431213916, 0.84465481427945577, 0.010898016421855776, -3.3993481067973175e-05]
    q32: [-3.3993481067973175e-05, -0.073126374300622438, -1.016015339706877, 0.17349782164340805, -0.2391086071012653, -0.17976532491660524]
    q41: [0.047755948061083187, 0.079422603180305029, 0, 0.089355564447364755, 0.76643908051265197, 0.90363238234545395]
    q42: [0.90363238234545395, 0.94505098657332487, 1.7999999999999832, 0.41673056813246184, 0, 0.047755948061083187]
properties:
  dtheta_plus: 0.74896678930593819
  step_length: 0.44999999999999996
  step_height: -0.10000000000000001
  step_duration: 1.3672519139601833
  speed: 0.32912735056745712
  max_abs_torque: 49.432906877546301
  min_normal_force_mg: 0.80575608271081545
  max_friction_ratio: 0.50000759552619189
  swing_clearance_mid: 0.070737561523476711
  cost_of_transport: 0.27051297558174359
  torque_cost: 1829.1412858291662
  zero_dynamics_eigenvalue: 0.55040013754241868
  impact_friction_ratio: 0.1687362185371192
  liftoff_velocity: 0.34882337958159138
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1829.14
  max_constraint_violation: 6.62799e-06
  feasible: true
  evaluations: 769
  seconds: 0.185365
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.1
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
  constraint.periodicity: 5.00784e-07
  constraint.eigenvalue: -0.3496
  constraint.phase_velocity: -0.115847
  constraint.torque_q31: -0.935728
  constraint.torque_q32: -0.973931
  constraint.torque_q41: -0.891395
  constraint.torque_q42: -0.988303
  constraint.normal_force: -0.606574
  constraint.friction+: 6.62799e-06
  constraint.friction-: -0.366286
  constraint.torso: -0.550613
  constraint.contact_pull: 3.0944e-07
  constraint.reach: -0.238045
  constraint.clearance: 2.45768e-06
  constraint.corner_previous_front: 1.07601e-07
  constraint.corner_current_front: -1.26811
  constraint.clearance_mid: -0.414751
  constraint.swing_descent: -5.73017
  constraint.touchdown_forward: -3.32535
  constraint.impact_friction+: -0.659415
  constraint.impact_friction-: -0.326646
  constraint.liftoff: -0.256448
  constraint.speed_min: -0.0970815
