format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46087250523412804
  theta_minus: 0.43923608771523309
bezier:
  degree: 5
  coefficients:
    q31: [-1.3506073998202375, -2.1006770534391177, -0.54406874828862251, 0.46331013741191068, 0.20588458983728333, 0.049482567123041388]
    q32: [0.049482567123041388, -0.35938562844401012, 1.4743606510836773, -1.5, -1.5, -1.3506073998202375]
    q41: [1.0277356677883183, 1.6990287882748811, 0, 2.2149911570699954e-18, 0, 0.027772919800482531]
    q42: [0.027772919800482531, 0.11632349118688554, 1.2260613859637579, 1.6475329440077864, 1.8, 1.0277356677883183]
properties:
  dtheta_plus: 0.77173546812205462
  step_length: 0.64999999999999991
  step_height: 0.10000000000000001
  step_duration: 1.3994352807170209
  speed: 0.46447306921329223
  max_abs_torque: 131.61302914727705
  min_normal_force_mg: 0.95029619167492718
  max_friction_ratio: 0.46185902334479961
  swing_clearance_mid: 0.21093898554807172
  cost_of_transport: 0.65464789837247184
  torque_cost: 8181.0501979146675
  zero_dynamics_eigenvalue: 0.36510313611086409
  impact_friction_ratio: 0.18188804386419033
  liftoff_velocity: 0.06941136339538001
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8181.05
  max_constraint_violation: 4.84796e-06
  feasible: true
  evaluations: 5117
  seconds: 0.87029
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: 1.05404e-07
  constraint.eigenvalue: -0.534897
  constraint.phase_velocity: -1.83115
  constraint.torque_q31: -0.680953
  constraint.torque_q32: -0.7941
  constraint.torque_q41: -0.230134
  constraint.torque_q42: -0.974397
  constraint.normal_force: -0.750296
  constraint.friction+: -0.0362452
  constraint.friction-: -0.144673
  constraint.torso: 4.84796e-06
  constraint.clearance: -8.39605e-08
  constraint.corner_current_back: -3.37031
  constraint.corner_target_near: -0.434652
  constraint.clearance_mid: -3.21878
  constraint.swing_descent: -11.4407
  constraint.impact_friction+: -0.670881
  constraint.impact_friction-: -0.312977
  constraint.liftoff: -0.0578514
  constraint.speed_min: -0.548242
