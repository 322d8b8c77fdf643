format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38451431337239961
  theta_minus: 0.29284186527228745
bezier:
  degree: 5
  coefficients:
    q31: [-1.1967449032265394, -1.7311957084138636, -0.83039961003448515, 0.48376881959388601, 0.11933615234090043, -0.10126646397882844]
    q32: [-0.10126646397882844, -0.55932047818966857, 1.3240425905647593, -1.2584658785826879, -1.5, -1.1967449032265394]
    q41: [0.9148087982942279, 1.2054430717112576, 6.9565889515709627e-22, 7.9541687703099141e-21, 0, 0.078564277088180021]
    q42: [0.078564277088180021, 0.22029436809829533, 1.8, 1.7175374756095683, 1.8, 0.9148087982942279]
properties:
  dtheta_plus: 0.59294771201626939
  step_length: 0.5
  step_height: 0.10000000000000001
  step_duration: 1.5027996635070187
  speed: 0.33271234492638335
  max_abs_torque: 124.86601498477359
  min_normal_force_mg: 1.2324733415728215
  max_friction_ratio: 0.39072266479041112
  swing_clearance_mid: 0.30835070968470646
  cost_of_transport: 0.64968727813456673
  torque_cost: 8449.0217931081297
  zero_dynamics_eigenvalue: 0.50370319343879266
  impact_friction_ratio: 0.029815245555629824
  liftoff_velocity: 0.09946462515284743
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8449.02
  max_constraint_violation: 1.65306e-06
  feasible: true
  evaluations: 5001
  seconds: 0.859303
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.1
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
  constraint.periodicity: -1.65306e-06
  constraint.eigenvalue: -0.396297
  constraint.phase_velocity: -0.583222
  constraint.torque_q31: -0.733283
  constraint.torque_q32: -0.704738
  constraint.torque_q41: -0.307041
  constraint.torque_q42: -0.959041
  constraint.normal_force: -1.03247
  constraint.friction+: -0.305549
  constraint.friction-: -0.234311
  constraint.torso: -9.74976e-12
  constraint.reach: -0.4
  constraint.clearance: 4.30683e-12
  constraint.corner_current_back: -4.38513
  constraint.corner_target_near: -1.1301
  constraint.clearance_mid: -5.16701
  constraint.swing_descent: -15.6212
  constraint.impact_friction+: -0.52958
  constraint.impact_friction-: -0.469976
  constraint.liftoff: -0.124074
  constraint.speed_min: -0.109077
