format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27481343261139968
  theta_minus: 0.64956227182361526
bezier:
  degree: 5
  coefficients:
    q31: [-0.065342909120066711, -0.49514215165488051, 0.21180071824547606, 0.56484222650253635, 0.45081775829287102, 0.39826264096740183]
    q32: [0.39826264096740183, -0.22346595920554146, -0.57120509998167102, -0.68764431769640533, -0.022484198562505931, -0.065342909120066711]
    q41: [0.004645857094276686, -0.093794990947761336, 2.1293730667615307e-16, 0.38654719197504989, 0.75923540304597925, 0.92618616578936952]
    q42: [0.92618616578936952, 1.0961159822877842, 1.8, 1.7721491916640606, 6.7250910354380998e-15, 0.004645857094276686]
properties:
  dtheta_plus: 0.59328612425412508
  step_length: 0.65000000000000013
  step_height: -0.20000000000000001
  step_duration: 1.6524783597409558
  speed: 0.39334857014520591
  max_abs_torque: 98.516828292928125
  min_normal_force_mg: 1.1865419262280292
  max_friction_ratio: 0.49999954029761967
  swing_clearance_mid: 0.14768899760274051
  cost_of_transport: 0.38681202248592578
  torque_cost: 4687.2403530416705
  zero_dynamics_eigenvalue: 0.40071328464655065
  impact_friction_ratio: 0.26538143869276587
  liftoff_velocity: 0.38329586617817468
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4687.22
  max_constraint_violation: 9.18009e-06
  feasible: true
  evaluations: 1394
  seconds: 0.225629
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.2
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
  constraint.periodicity: -9.18009e-06
  constraint.eigenvalue: -0.499287
  constraint.phase_velocity: -0.000413903
  constraint.torque_q31: -0.747845
  constraint.torque_q32: -0.987961
  constraint.torque_q41: -0.570521
  constraint.torque_q42: -0.982391
  constraint.normal_force: -0.986772
  constraint.friction+: -4.99738e-07
  constraint.friction-: -0.442907
  constraint.torso: -0.458557
  constraint.contact_pull: 8.82508e-06
  constraint.reach: -0.4
  constraint.clearance: -5.67206e-07
  constraint.corner_previous_front: -1.47925e-06
  constraint.corner_current_front: -3.08551
  constraint.clearance_mid: -1.95378
  constraint.swing_descent: -5.9457
  constraint.touchdown_forward: -3.09144e-06
  constraint.impact_friction+: -0.739774
  constraint.impact_friction-: -0.226769
  constraint.liftoff: -0.194736
  constraint.speed_min: -0.311343
