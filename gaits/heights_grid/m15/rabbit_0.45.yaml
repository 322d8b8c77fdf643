format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26507441880857729
  theta_minus: 0.30877106038179591
bezier:
  degree: 5
  coefficients:
    q31: [-0.53675223311184073, -0.39605343188224912, -0.18006665888469855, 0.17303957486625074, 0.044033804155549111, 0.19083291116684342]
    q32: [0.19083291116684342, 0.1472982180640855, 0.11099023985273206, -0.12818643877978456, -1.0372731401197837, -0.53675223311184073]
    q41: [0.32077573868005549, 0.1032385205897329, 0, 0.010928784929162281, 0, 0.01329640850343345]
    q42: [0.01329640850343345, 0.11764655096339963, 0.9330720991132575, 0.85348479545010725, 1.747472730534507, 0.32077573868005549]
properties:
  dtheta_plus: 0.81925048262202782
  step_length: 0.4499999999999999
  step_duration: 1.0642002386415474
  speed: 0.42285275238654835
  max_abs_torque: 51.05356204034922
  min_normal_force_mg: 0.89933982439590943
  max_friction_ratio: 0.3229042016952236
  swing_clearance_mid: 0.11658488944334283
  cost_of_transport: 0.23740385150723253
  torque_cost: 437.58807446996406
  zero_dynamics_eigenvalue: 0.62371765824714243
  impact_friction_ratio: 0.4105982319214096
  liftoff_velocity: 0.42586518817939034
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 437.583
  max_constraint_violation: 7.58272e-06
  feasible: true
  evaluations: 3298
  seconds: 0.545403
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -7.58272e-06
  constraint.eigenvalue: -0.276282
  constraint.phase_velocity: -1.95231
  constraint.torque_q31: -0.978067
  constraint.torque_q32: -0.965466
  constraint.torque_q41: -0.991614
  constraint.torque_q42: -0.884155
  constraint.normal_force: -0.699335
  constraint.friction+: -0.159268
  constraint.friction-: -0.389503
  constraint.torso: -0.761085
  constraint.reach: -0.4
  constraint.clearance: -0.0655465
  constraint.clearance_mid: -1.3317
  constraint.swing_descent: -4.56371
  constraint.impact_friction+: -0.842356
  constraint.impact_friction-: -0.0827018
  constraint.liftoff: -0.326041
  constraint.speed_min: -0.409571
