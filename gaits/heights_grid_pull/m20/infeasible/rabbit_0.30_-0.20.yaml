format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.011979401522609873
  theta_minus: 0.45556954190100335
bezier:
  degree: 5
  coefficients:
    q31: [0.25549207599520374, 0.46318020803942916, 0.65222729164767723, 0.43569358480512449, 0.3325079543747575, 0.25556894190100349]
    q32: [0.25556894190100349, 0.35877884531968074, 1.5, -0.48085603555627943, -0.16591789577474469, 0.25549207599520374]
    q41: [0.26505704496437282, 0.067661905655228755, 0.42171575494576397, 0.80165003629059406, 1.0212986139838491, 1.2000012]
    q42: [1.2000012, 1.1958607206083778, 0.68375147786628754, 1.8, 1.1735724068910589, 0.26505704496437282]
properties:
  dtheta_plus: 1.2940938450099808
  step_length: 0.29999999999999999
  step_height: -0.20000000000000001
  step_duration: 0.303604076359896
  speed: 0.98812902513329992
  max_abs_torque: 244.55890972414676
  min_normal_force_mg: 0.31838177879627222
  max_friction_ratio: 1.4100555553488803
  swing_clearance_mid: 0.13677882391246354
  cost_of_transport: 2.9665487962772854
  torque_cost: 42667.69502058957
  zero_dynamics_eigenvalue: 0.59840680229041743
  impact_friction_ratio: 0.090992992294895339
  liftoff_velocity: 0.48942494381129609
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.3 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.20.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 24418.9
  max_constraint_violation: 0.430048
  feasible: false
  evaluations: 2383
  seconds: 0.43099
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 0.430048
  constraint.eigenvalue: -0.301593
  constraint.phase_velocity: -19.2172
  constraint.torque_q31: 0.345255
  constraint.torque_q32: -0.219099
  constraint.torque_q41: -0.191407
  constraint.torque_q42: -0.974379
  constraint.normal_force: -0.783981
  constraint.friction+: -0.280134
  constraint.friction-: -0.0151589
  constraint.torso: -0.0709095
  constraint.contact_pull: 0.300019
  constraint.reach: -0.4
  constraint.clearance: 0.000299489
  constraint.corner_previous_front: 0.00208534
  constraint.corner_current_front: -1.32572
  constraint.clearance_mid: -1.73558
  constraint.swing_descent: -10.9651
  constraint.touchdown_forward: 0.000352442
  constraint.impact_friction+: -0.407324
  constraint.impact_friction-: -0.588561
  constraint.liftoff: -0.248701
  constraint.speed_min: -1.35545
