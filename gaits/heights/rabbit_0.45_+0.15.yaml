format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37300117195893423
  theta_minus: 0.26618287881516717
bezier:
  degree: 5
  coefficients:
    q31: [-1.3569977442481411, -2.7883780195708274, -0.46564396088019266, -1.0005270368864061, 1.1105364600847105, -0.24227730787069734]
    q32: [-0.24227730787069734, -1.7765532338481678, 1.4761200247397033, -1.477747400517857, -1.4968695453852123, -1.3569977442481411]
    q41: [1.1939209230333743, 1.2916884266992861, 1.5544760079821156e-08, 1.26460865570616, 5.0458017365734688e-23, 0.24284815182668942]
    q42: [0.24284815182668942, 0.49191528166680032, 1.8, 1.8, 1.8, 1.1939209230333743]
properties:
  dtheta_plus: 0.36438701911765753
  step_length: 0.44999999999999996
  step_height: 0.14999999999999999
  step_duration: 1.2584951398696593
  speed: 0.35756991484814621
  max_abs_torque: 78.295513218007102
  min_normal_force_mg: 0.66879537428589786
  max_friction_ratio: 0.30998173333335444
  swing_clearance_mid: 0.28065209096447358
  cost_of_transport: 1.3842912734740014
  torque_cost: 11062.491284747159
  zero_dynamics_eigenvalue: 0.47586761709247016
  impact_friction_ratio: 0.5191495971892508
  liftoff_velocity: 0.12258436211570271
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 11062.5
  max_constraint_violation: 8.87243e-07
  feasible: true
  evaluations: 1370
  seconds: 0.21803
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.15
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
  constraint.periodicity: -8.87243e-07
  constraint.eigenvalue: -0.424132
  constraint.phase_velocity: -2.31945
  constraint.torque_q31: -0.737737
  constraint.torque_q32: -0.900466
  constraint.torque_q41: -0.779391
  constraint.torque_q42: -0.980813
  constraint.normal_force: -0.468795
  constraint.friction+: -0.37429
  constraint.friction-: -0.248865
  constraint.clearance: 1.11933e-07
  constraint.corner_current_back: -4.17568
  constraint.corner_target_near: -3.18696
  constraint.clearance_mid: -4.61304
  constraint.swing_descent: -34.4627
  constraint.impact_friction+: -0.0717568
  constraint.impact_friction-: -0.993274
  constraint.liftoff: -0.31264
