format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12312656961544063
  theta_minus: 0.50105691769676552
bezier:
  degree: 5
  coefficients:
    q31: [-0.086297614787366889, 0.13324888909523458, -0.054851499424804107, 0.25432452387961574, 0.17944684064831176, 0.18344614292691061]
    q32: [0.18344614292691061, 0.068964906387543934, -0.75807424685212021, -0.56449749170849517, -0.38657811433623263, -0.086297614787366889]
    q41: [0.11782359235883057, -0.10236059414546718, 0, 0.12365898277130932, 0.54569329290805946, 0.82670305155468771]
    q42: [0.82670305155468771, 1.2082163416613905, 1.8, 1.8, 1.0681826854956327, 0.11782359235883057]
properties:
  dtheta_plus: 0.87407718944831259
  step_length: 0.4499999999999999
  step_height: -0.14999999999999999
  step_duration: 0.63652234401461605
  speed: 0.70696654128714587
  max_abs_torque: 24.415219154343408
  min_normal_force_mg: 0.19582323405658333
  max_friction_ratio: 0.27874497857545222
  swing_clearance_mid: 0.22757447831754424
  cost_of_transport: 0.25051621001990532
  torque_cost: 183.03398338706444
  zero_dynamics_eigenvalue: 0.28932436164438086
  impact_friction_ratio: 0.19137801464056867
  liftoff_velocity: 0.72405297495242449
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 183.033
  max_constraint_violation: 8.67848e-06
  feasible: true
  evaluations: 681
  seconds: 0.10719
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.15
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -8.67848e-06
  constraint.eigenvalue: -0.610676
  constraint.phase_velocity: -8.71324
  constraint.torque_q31: -0.996899
  constraint.torque_q32: -0.986612
  constraint.torque_q41: -0.981464
  constraint.torque_q42: -0.973506
  constraint.normal_force: 4.89658e-06
  constraint.friction+: -0.0774641
  constraint.friction-: -0.116501
  constraint.torso: -0.840432
  constraint.reach: -0.4
  constraint.clearance: -1.31727e-07
  constraint.corner_previous_front: -0.0739805
  constraint.corner_current_front: -3.67116
  constraint.clearance_mid: -3.55149
  constraint.swing_descent: -5.94201
  constraint.impact_friction+: -0.679054
  constraint.impact_friction-: -0.303121
  constraint.liftoff: -0.323333
  constraint.speed_min: -1.35657
