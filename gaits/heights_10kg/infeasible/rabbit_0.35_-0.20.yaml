format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: 0.024082143875694857
  theta_minus: 0.55283693034265402
bezier:
  degree: 5
  coefficients:
    q31: [0.080579723418663568, 0.74597270652397119, -0.059634342690020853, 0.43666441436763176, 0.079193316764565397, 0.17036687377425302]
    q32: [0.17036687377425302, 0.50677831925424022, -0.82115601220613932, -0.22786830459954407, -0.3132315704709101, 0.080579723418663568]
    q41: [0.11635161843201476, -0.19898350185633379, 8.0440753343380092e-10, 0, 0.68533623509265373, 0.99428689065475417]
    q42: [0.99428689065475417, 1.2892568108287417, 1.7999999999740388, 1.8, 1.0163355719091083, 0.11635161843201476]
properties:
  dtheta_plus: 1.5834692697058266
  step_length: 0.34999999999999998
  step_height: -0.20000000000000001
  step_duration: 1.3801071420889115
  speed: 0.25360349883433303
  max_abs_torque: 9254.1086109327425
  min_normal_force_mg: -12.789609172062521
  max_friction_ratio: 77.656815661426251
  swing_clearance_mid: 0.24330644232490756
  cost_of_transport: 3.5868223155429351
  torque_cost: 160215.60567534796
  zero_dynamics_eigenvalue: 0.0019725847283648006
  impact_friction_ratio: 0.050518357623060332
  liftoff_velocity: 1.249310693108082
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.15.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4.73378e+07
  max_constraint_violation: 151.908
  feasible: false
  evaluations: 255
  seconds: 0.100407
  nlopt_status: "stopped: bug: more than iter SQP iterations"
  settings.step_length: 0.35
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: 4.08149
  constraint.eigenvalue: -0.898027
  constraint.phase_velocity: 1.06083
  constraint.torque_q31: 151.908
  constraint.torque_q32: 4.1786
  constraint.torque_q41: 70.1052
  constraint.torque_q42: 1.60096
  constraint.normal_force: 12.9694
  constraint.friction+: 3.94346
  constraint.friction-: 8.8259
  constraint.torso: -0.635499
  constraint.clearance: -0.0379706
  constraint.corner_previous_front: 0.010975
  constraint.corner_current_front: -3.49953
  constraint.clearance_mid: -3.86613
  constraint.swing_descent: -9.77064
  constraint.impact_friction+: -0.549817
  constraint.impact_friction-: -0.448909
  constraint.liftoff: -0.327257
