format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14771632070355956
  theta_minus: 0.44899913880390274
bezier:
  degree: 5
  coefficients:
    q31: [-0.13793496063419908, 0.075957697727392859, 0.026048801878312929, 0.14662851662793888, 0.19987403184136399, 0.22312862123881322]
    q32: [0.22312862123881322, 0.090560996578296332, -0.49869643751073972, -0.79740048593161772, -0.46808068773428896, -0.13793496063419908]
    q41: [0.11473773268651277, -0.072779394996989211, 1.6509042718900737e-17, 0, 0.30296434000928302, 0.58604148795541278]
    q42: [0.58604148795541278, 1.0322467374345683, 1.8, 1.8, 1.0373459018272673, 0.11473773268651277]
properties:
  dtheta_plus: 0.96660201878656615
  step_length: 0.44999999999999996
  step_height: -0.10000000000000001
  step_duration: 0.61441651178864787
  speed: 0.73240219194303602
  max_abs_torque: 19.26804672144042
  min_normal_force_mg: 0.18865068469499197
  max_friction_ratio: 0.33263350223379062
  swing_clearance_mid: 0.22298340397083188
  cost_of_transport: 0.18767698585795936
  torque_cost: 106.35608010972183
  zero_dynamics_eigenvalue: 0.36770408922117098
  impact_friction_ratio: 0.21933902626912785
  liftoff_velocity: 0.7658902528843643
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 106.356
  max_constraint_violation: 6.34082e-06
  feasible: true
  evaluations: 646
  seconds: 0.108081
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.1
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
  constraint.periodicity: -5.91796e-06
  constraint.eigenvalue: -0.532296
  constraint.phase_velocity: -10.5557
  constraint.torque_q31: -0.998311
  constraint.torque_q32: -0.992238
  constraint.torque_q41: -0.993787
  constraint.torque_q42: -0.9835
  constraint.normal_force: 6.34082e-06
  constraint.friction+: -0.0492287
  constraint.friction-: -0.143974
  constraint.torso: -0.888083
  constraint.clearance: -1.81681e-08
  constraint.corner_previous_front: -0.204604
  constraint.corner_current_front: -3.41151
  constraint.clearance_mid: -3.45967
  constraint.swing_descent: -4.80756
  constraint.impact_friction+: -0.702636
  constraint.impact_friction-: -0.274144
  constraint.liftoff: -0.374414
  constraint.speed_min: -1.44135
