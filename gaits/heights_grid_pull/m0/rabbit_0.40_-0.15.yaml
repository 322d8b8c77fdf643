format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23346853628852343
  theta_minus: 0.33319415915635203
bezier:
  degree: 5
  coefficients:
    q31: [-0.27513463937144811, -0.31776847421286503, -0.22784256518242094, 0.80051227563906169, -0.1461984656154168, -0.20281129033215464]
    q32: [-0.20281129033215464, -0.3828778984681277, -0.48913820125218077, -0.22431170908403328, -0.50820422051375036, -0.27513463937144811]
    q41: [0.21132130718883571, -0.032775348669647597, 0, 0.34218705038023833, 1.0375181670497751, 1.2]
    q42: [1.2, 1.2197471609415635, 1.1984169451878453, 1.5456386406002123, 0.69105099483042542, 0.21132130718883571]
properties:
  dtheta_plus: 0.56446014153715807
  step_length: 0.40000000000000002
  step_height: -0.14999999999999999
  step_duration: 1.3258433213630969
  speed: 0.30169477309638731
  max_abs_torque: 63.780336091694863
  min_normal_force_mg: 0.7935497443402747
  max_friction_ratio: 0.50000005500727884
  swing_clearance_mid: 0.12956683563861321
  cost_of_transport: 0.47817400666008086
  torque_cost: 3250.1698374885873
  zero_dynamics_eigenvalue: 0.49187538292850858
  impact_friction_ratio: 0.13141518907875741
  liftoff_velocity: 0.29074400153303454
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3250.16
  max_constraint_violation: 3.60246e-06
  feasible: true
  evaluations: 2754
  seconds: 0.612512
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -3.19094e-06
  constraint.eigenvalue: -0.408125
  constraint.phase_velocity: -0.30373
  constraint.torque_q31: -0.936131
  constraint.torque_q32: -0.969641
  constraint.torque_q41: -0.820442
  constraint.torque_q42: -0.998448
  constraint.normal_force: -0.594007
  constraint.friction+: 6.59016e-07
  constraint.friction-: -0.369017
  constraint.torso: -0.50138
  constraint.contact_pull: 3.60246e-06
  constraint.reach: -0.4
  constraint.clearance: -3.67466e-08
  constraint.corner_previous_front: -3.86419e-07
  constraint.corner_current_front: -2.17181
  constraint.clearance_mid: -1.59134
  constraint.swing_descent: -7.2869
  constraint.touchdown_forward: 2.85769e-07
  constraint.impact_friction+: -0.626033
  constraint.impact_friction-: -0.365443
  constraint.liftoff: -0.213633
  constraint.speed_min: -0.00569563
