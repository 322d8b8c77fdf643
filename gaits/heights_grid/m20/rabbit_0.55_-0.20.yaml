format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13108132552057714
  theta_minus: 0.64534601348027143
bezier:
  degree: 5
  coefficients:
    q31: [-0.087640301514998104, 0.14355590892309927, -0.062306447583724757, 0.31339044704278446, 0.29573215674668235, 0.35859190708135225]
    q32: [0.35859190708135225, 0.24318266031206792, -0.74934835629586594, -0.50887187578242898, -0.44831641825566781, -0.087640301514998104]
    q41: [0.11351201517630391, -0.11557426245514285, 2.9174123051408206e-17, 0.17309006832740342, 0.53886708200361444, 0.77390227598530026]
    q42: [0.77390227598530026, 1.1359934839945662, 1.8, 1.8, 1.2784009988796545, 0.11351201517630391]
properties:
  dtheta_plus: 0.99230905687150206
  step_length: 0.55000000000000016
  step_height: -0.20000000000000001
  step_duration: 0.64332007792802659
  speed: 0.85493989519402669
  max_abs_torque: 40.926631140135918
  min_normal_force_mg: 0.19923234711979693
  max_friction_ratio: 0.33996039238048198
  swing_clearance_mid: 0.23474375152392718
  cost_of_transport: 0.28308198627995024
  torque_cost: 234.75659215214816
  zero_dynamics_eigenvalue: 0.25423714910550538
  impact_friction_ratio: 0.19799416417061197
  liftoff_velocity: 0.71245775350373941
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 234.757
  max_constraint_violation: 1.54534e-06
  feasible: true
  evaluations: 649
  seconds: 0.106193
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.2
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
  constraint.periodicity: 5.15995e-07
  constraint.eigenvalue: -0.645763
  constraint.phase_velocity: -13.0926
  constraint.torque_q31: -0.993973
  constraint.torque_q32: -0.985068
  constraint.torque_q41: -0.990283
  constraint.torque_q42: -0.925556
  constraint.normal_force: 1.54534e-06
  constraint.friction+: -0.0747822
  constraint.friction-: -0.084282
  constraint.torso: -0.833005
  constraint.reach: -0.4
  constraint.clearance: 4.41961e-07
  constraint.corner_previous_front: -1.15369e-07
  constraint.corner_current_front: -3.99938
  constraint.clearance_mid: -3.69488
  constraint.swing_descent: -5.30916
  constraint.impact_friction+: -0.684702
  constraint.impact_friction-: -0.296255
  constraint.liftoff: -0.257305
  constraint.speed_min: -1.8498
