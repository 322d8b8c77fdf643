format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15795179163808862
  theta_minus: 0.26776094602181566
bezier:
  degree: 5
  coefficients:
    q31: [-0.12653486233239516, -0.14894766449975638, 0.1306937681049756, 0.15167672939477581, -0.098635162700093607, -0.20937715851906713]
    q32: [-0.20937715851906713, -0.4631626602738973, -0.9297045042861013, -0.84111179969664895, -0.39583270533925025, -0.12653486233239516]
    q41: [0.18288993230684725, -0.086033330468710201, 0.0019640658121878696, 0.53903169219774338, 0.95473180309660499, 1.2]
    q42: [1.2, 1.3848599149807357, 1.7900209372329057, 1.8, 0.75901117630338677, 0.18288993230684725]
properties:
  dtheta_plus: 0.36577542960204446
  step_length: 0.29999999999999999
  step_height: -0.14999999999999999
  step_duration: 0.99999362845570261
  speed: 0.30000191147546823
  max_abs_torque: 82.699422335871219
  min_normal_force_mg: 1.0035071184583828
  max_friction_ratio: 0.20380745283741378
  swing_clearance_mid: 0.20470063711142172
  cost_of_transport: 0.78604098913353171
  torque_cost: 5234.7499738976821
  zero_dynamics_eigenvalue: 0.47924047614904475
  impact_friction_ratio: 0.075813906711356724
  liftoff_velocity: 0.3210202168153749
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, height -0.15 m, degree 5, started from rabbit_0.30_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5234.75
  max_constraint_violation: 3.19254e-06
  feasible: true
  evaluations: 3139
  seconds: 0.77663
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 1.14354e-06
  constraint.eigenvalue: -0.42076
  constraint.phase_velocity: -1.24157
  constraint.torque_q31: -0.941529
  constraint.torque_q32: -0.98797
  constraint.torque_q41: -0.696499
  constraint.torque_q42: -0.998652
  constraint.normal_force: -0.803507
  constraint.friction+: -0.316336
  constraint.friction-: -0.538123
  constraint.torso: -0.660932
  constraint.contact_pull: 2.77942e-06
  constraint.reach: -0.4
  constraint.clearance: -2.51804e-07
  constraint.corner_previous_front: -0.0270066
  constraint.corner_current_front: -4.05772
  constraint.clearance_mid: -3.09401
  constraint.swing_descent: -10.264
  constraint.touchdown_forward: 3.19254e-06
  constraint.impact_friction+: -0.574166
  constraint.impact_friction-: -0.422972
  constraint.liftoff: -0.314938
  constraint.speed_min: -2.44125e-06
