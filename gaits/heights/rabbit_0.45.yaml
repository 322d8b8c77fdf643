format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26256960250744987
  theta_minus: 0.31190348932306328
bezier:
  degree: 5
  coefficients:
    q31: [-0.62411090189117835, -0.45995419830312628, -0.23617610204863335, -0.037823778225232273, -0.022352992841401284, 0.097388673811317494]
    q32: [0.097388673811317494, 0.08753590638757533, -0.20141677770349806, -0.82919547380455694, -1.0248191046754658, -0.62411090189117835]
    q41: [0.34431037427117744, 0.17477208624047347, 0.00025718410375790237, 0.1073358772743694, 0, 0.05025740652721198]
    q42: [0.05025740652721198, 0.18102647718964396, 1.3912372313807813, 1.7165076351556137, 1.4047702106221831, 0.34431037427117744]
properties:
  dtheta_plus: 0.98951305827549885
  step_length: 0.44999999999999984
  step_duration: 0.86922955188889994
  speed: 0.51769984007344971
  max_abs_torque: 23.353248223550512
  min_normal_force_mg: 0.65554305186632522
  max_friction_ratio: 0.45091231671345822
  swing_clearance_mid: 0.17452865563292899
  cost_of_transport: 0.16855275146411178
  torque_cost: 233.31420557678362
  zero_dynamics_eigenvalue: 0.57219290989143345
  impact_friction_ratio: 0.41107316163176422
  liftoff_velocity: 0.50225343661239008
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 233.313
  max_constraint_violation: 3.96832e-06
  feasible: true
  evaluations: 3968
  seconds: 0.670169
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -3.96832e-06
  constraint.eigenvalue: -0.327807
  constraint.phase_velocity: -3.8648
  constraint.torque_q31: -0.985784
  constraint.torque_q32: -0.993367
  constraint.torque_q41: -0.993351
  constraint.torque_q42: -0.975761
  constraint.normal_force: -0.455542
  constraint.friction+: -0.0977328
  constraint.friction-: -0.349164
  constraint.clearance: -0.0652064
  constraint.clearance_mid: -2.49057
  constraint.swing_descent: -4.76378
  constraint.impact_friction+: -0.935145
  constraint.impact_friction-: -0.174739
  constraint.liftoff: -0.351205
