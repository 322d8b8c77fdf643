format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37133381643076491
  theta_minus: 0.4025203049300804
bezier:
  degree: 5
  coefficients:
    q31: [-0.88959676533687504, -1.067879326857381, -0.30291718933048861, 0.18574869230820482, -0.1326039368361272, 0.037179156640266275]
    q32: [0.037179156640266275, -0.16148795228419735, 0.010230439575541405, -0.16761828974205306, -1.3078433816617592, -0.88959676533687504]
    q41: [0.31842811407074351, 0.50423542440919877, 2.6469779601696886e-21, 0, 1.6940658945086007e-21, 0.012584512838151285]
    q42: [0.012584512838151285, 0.190121209537092, 1.3523386360592973, 0.69738607448504308, 1.433166414431895, 0.31842811407074351]
properties:
  dtheta_plus: 0.88337721568520566
  step_length: 0.60000000000000009
  step_duration: 1.1857117353299715
  speed: 0.50602518480853709
  max_abs_torque: 55.440143032533456
  min_normal_force_mg: 0.47830869195711379
  max_friction_ratio: 0.49999997832254084
  swing_clearance_mid: 0.12790015201777155
  cost_of_transport: 0.19335468097400699
  torque_cost: 971.56176848857649
  zero_dynamics_eigenvalue: 0.47478244244100937
  impact_friction_ratio: 0.45699582312378856
  liftoff_velocity: 0.42584328671778854
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 971.559
  max_constraint_violation: 2.47448e-06
  feasible: true
  evaluations: 2074
  seconds: 0.599659
  nlopt_status: 3
  settings.step_length: 0.6
  settings.speed: free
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
  constraint.periodicity: -2.47448e-06
  constraint.eigenvalue: -0.425218
  constraint.phase_velocity: -2.72684
  constraint.torque_q31: -0.903111
  constraint.torque_q32: -0.863394
  constraint.torque_q41: -0.995919
  constraint.torque_q42: -0.968975
  constraint.normal_force: -0.278307
  constraint.friction+: 1.18676e-07
  constraint.friction-: -0.366712
  constraint.clearance: -0.118068
  constraint.clearance_mid: -1.558
  constraint.swing_descent: -3.42113
  constraint.impact_friction+: -0.870412
  constraint.impact_friction-: -0.0391134
  constraint.liftoff: -0.251443
