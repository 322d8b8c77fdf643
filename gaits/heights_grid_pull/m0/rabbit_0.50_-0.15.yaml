format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27719695449206883
  theta_minus: 0.42823246392516634
bezier:
  degree: 5
  coefficients:
    q31: [-0.26965721416060962, -0.51542540356863187, -0.18164390879996806, 0.99189109509671758, 0.026414957656649161, -0.045473961386341605]
    q32: [-0.045473961386341605, -0.3534755835286425, -0.62848995525399376, -0.12319699586312385, -0.39621578826552317, -0.26965721416060962]
    q41: [0.15458300316656576, 0.049892439171765432, 1.7838823550313837e-15, 0.29870371863641226, 0.97925663192407231, 1.1170753344525002]
    q42: [1.1170753344525002, 1.105205931808237, 1.4310571247565471, 1.8, 0.49300139352664057, 0.15458300316656576]
properties:
  dtheta_plus: 0.63200217319608099
  step_length: 0.5
  step_height: -0.14999999999999999
  step_duration: 1.3990680296189022
  speed: 0.35738076306139094
  max_abs_torque: 64.861729485570649
  min_normal_force_mg: 0.80417588819412045
  max_friction_ratio: 0.49999644329172022
  swing_clearance_mid: 0.15282839409132903
  cost_of_transport: 0.39572360298147152
  torque_cost: 2914.3318519226641
  zero_dynamics_eigenvalue: 0.49668972581836235
  impact_friction_ratio: 0.19571587236838917
  liftoff_velocity: 0.29971102260513438
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:34Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2914.3
  max_constraint_violation: 9.53909e-06
  feasible: true
  evaluations: 785
  seconds: 0.195489
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.15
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
  constraint.periodicity: -9.53909e-06
  constraint.eigenvalue: -0.40331
  constraint.phase_velocity: -0.562305
  constraint.torque_q31: -0.934095
  constraint.torque_q32: -0.979962
  constraint.torque_q41: -0.81533
  constraint.torque_q42: -0.98566
  constraint.normal_force: -0.605004
  constraint.friction+: -1.90705e-06
  constraint.friction-: -0.371471
  constraint.torso: -0.382597
  constraint.contact_pull: 6.39468e-06
  constraint.reach: -0.4
  constraint.clearance: -8.04259e-07
  constraint.corner_previous_front: -1.85573e-06
  constraint.corner_current_front: -2.66381
  constraint.clearance_mid: -2.05657
  constraint.swing_descent: -5.98253
  constraint.touchdown_forward: -4.36807e-06
  constraint.impact_friction+: -0.682762
  constraint.impact_friction-: -0.298619
  constraint.liftoff: -0.193013
  constraint.speed_min: -0.191479
