format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.32177177964731191
  theta_minus: 0.61767678916099589
bezier:
  degree: 5
  coefficients:
    q31: [-0.12893322487140174, -1.6144260441466101, 0.87996369094596183, 0.82532145253265488, 0.58163103779135172, 0.28269921011938021]
    q32: [0.28269921011938021, -1.1918255534453983, 0.029180272593755805, -0.32180232152373345, 0.18210115769891036, -0.12893322487140174]
    q41: [0.027413240601381509, 0.16764520848264516, 1.045087303736792e-19, 0.58651606140077528, 0.9336674191041362, 1.0830455082364332]
    q42: [1.0830455082364332, 1.1242044080214673, 1.7999999999998597, 1.7999999999999687, 0, 0.027413240601381509]
properties:
  dtheta_plus: 0.47276116244546273
  step_length: 0.64999999999999991
  step_height: -0.20000000000000001
  step_duration: 1.5154249913480513
  speed: 0.42892258192323346
  max_abs_torque: 75.037924067007395
  min_normal_force_mg: 0.79352218443156353
  max_friction_ratio: 0.39882482236432826
  swing_clearance_mid: 0.1480500424948456
  cost_of_transport: 0.43819409801030851
  torque_cost: 3745.0983157681931
  zero_dynamics_eigenvalue: 0.50798268842735605
  impact_friction_ratio: 0.2926199801355277
  liftoff_velocity: 0.28433724058265764
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3745.05
  max_constraint_violation: 9.67215e-06
  feasible: true
  evaluations: 903
  seconds: 0.225246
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
  constraint.periodicity: -9.67215e-06
  constraint.eigenvalue: -0.392017
  constraint.phase_velocity: -1.41699
  constraint.torque_q31: -0.867244
  constraint.torque_q32: -0.992565
  constraint.torque_q41: -0.750146
  constraint.torque_q42: -0.990217
  constraint.normal_force: -0.593519
  constraint.friction+: -0.0853597
  constraint.friction-: -0.303342
  constraint.torso: -3.3258e-07
  constraint.contact_pull: 6.15152e-06
  constraint.reach: -0.4
  constraint.clearance: -6.8747e-07
  constraint.corner_previous_front: -2.08365e-06
  constraint.corner_current_front: -3.06485
  constraint.clearance_mid: -1.961
  constraint.swing_descent: -5.84469
  constraint.touchdown_forward: -3.66142e-06
  constraint.impact_friction+: -0.76072
  constraint.impact_friction-: -0.199034
  constraint.liftoff: -0.167094
  constraint.speed_min: -0.430307
