format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10448697054971962
  theta_minus: 0.61265602979919276
bezier:
  degree: 5
  coefficients:
    q31: [-0.0045794071381981549, 0.21976760369325635, 0.22537377386544286, 0.4102468895045599, 0.33582390571718101, 0.35656750860263647]
    q32: [0.35656750860263647, 0.31359183223527287, -0.26426894537316292, -0.29687165654894959, -0.26427843993651073, -0.0045794071381981549]
    q41: [0.16167438641774498, -0.047017538103802436, 1.309180873070045e-16, 0.29005167156179051, 0.64447465677163718, 0.8736665556339005]
    q42: [0.8736665556339005, 1.1165521782552028, 1.8, 1.8, 1.1572172514436088, 0.16167438641774498]
properties:
  dtheta_plus: 1.0369044705469403
  step_length: 0.49999999999999994
  step_height: -0.20000000000000001
  step_duration: 0.584207843855159
  speed: 0.85585978562102893
  max_abs_torque: 32.623834534628003
  min_normal_force_mg: 0.19915078331523203
  max_friction_ratio: 0.30948654800185527
  swing_clearance_mid: 0.24560341628853113
  cost_of_transport: 0.24079067468244508
  torque_cost: 194.27238134446932
  zero_dynamics_eigenvalue: 0.26325963114227724
  impact_friction_ratio: 0.22323686531341178
  liftoff_velocity: 0.68486378976722806
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 194.272
  max_constraint_violation: 7.30249e-06
  feasible: true
  evaluations: 596
  seconds: 0.0948969
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -7.30249e-06
  constraint.eigenvalue: -0.63674
  constraint.phase_velocity: -16.6866
  constraint.torque_q31: -0.995411
  constraint.torque_q32: -0.992205
  constraint.torque_q41: -0.992664
  constraint.torque_q42: -0.952697
  constraint.normal_force: 7.26523e-06
  constraint.friction+: -0.0802409
  constraint.friction-: -0.126421
  constraint.clearance: -1.29995e-07
  constraint.corner_previous_front: -0.0475057
  constraint.corner_current_front: -3.57716
  constraint.clearance_mid: -3.91207
  constraint.swing_descent: -6.27689
  constraint.impact_friction+: -0.80346
  constraint.impact_friction-: -0.367712
  constraint.liftoff: -0.256945
