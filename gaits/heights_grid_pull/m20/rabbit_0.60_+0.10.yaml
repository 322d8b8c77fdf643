format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43621465576235607
  theta_minus: 0.38599614346499717
bezier:
  degree: 5
  coefficients:
    q31: [-1.2312501837627057, -1.9739497758794089, -0.77650928207418723, 0.64085285157307681, 0.28107149918998403, 0.06329015499114099]
    q32: [0.06329015499114099, -0.43771475851454922, 1.3745749446702198, -1.4203979801807212, -1.5, -1.2312501837627057]
    q41: [0.97234834819657212, 1.4907063081971357, 2.1853450039160949e-19, 8.3161694761427207e-18, 8.4703294725430034e-21, 0.027689269143585271]
    q42: [0.027689269143585271, 0.1156698241988255, 1.2397303908224628, 0.66797160939665345, 1.6898378987542069, 0.97234834819657212]
properties:
  dtheta_plus: 0.6636296079338726
  step_length: 0.59999999999999998
  step_height: 0.10000000000000001
  step_duration: 1.446072977049788
  speed: 0.4149168192217329
  max_abs_torque: 120.77710608192467
  min_normal_force_mg: 1.1316827800178633
  max_friction_ratio: 0.40604320355502971
  swing_clearance_mid: 0.10356178096848312
  cost_of_transport: 0.67371370514017492
  torque_cost: 9015.0038947013018
  zero_dynamics_eigenvalue: 0.43281662567783602
  impact_friction_ratio: 0.0059734686303324529
  liftoff_velocity: 0.077850756100649871
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9014.98
  max_constraint_violation: 8.50929e-06
  feasible: true
  evaluations: 4539
  seconds: 1.22402
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.1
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
  constraint.periodicity: -8.50929e-06
  constraint.eigenvalue: -0.467183
  constraint.phase_velocity: -1.74937
  constraint.torque_q31: -0.692761
  constraint.torque_q32: -0.810862
  constraint.torque_q41: -0.352182
  constraint.torque_q42: -0.976521
  constraint.normal_force: -0.931681
  constraint.friction+: -0.143433
  constraint.friction-: -0.197325
  constraint.torso: 1.80242e-06
  constraint.contact_pull: -0.674402
  constraint.reach: -0.106612
  constraint.clearance: -1.07314e-07
  constraint.corner_current_back: -1.46971
  constraint.corner_target_near: -2.6194
  constraint.clearance_mid: -1.07124
  constraint.swing_descent: -14.4704
  constraint.touchdown_forward: -9.87158e-07
  constraint.impact_friction+: -0.494018
  constraint.impact_friction-: -0.505964
  constraint.liftoff: -0.0793482
  constraint.speed_min: -0.383231
