format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30435796016060029
  theta_minus: 0.33454941437477442
bezier:
  degree: 5
  coefficients:
    q31: [-0.61095193263934844, -0.51381434041728313, -0.065141698216528127, 0.11080392159762674, -0.039226855956764083, 0.15742844538540102]
    q32: [0.15742844538540102, 0.11481904928242248, 0.034996559649769637, -0.69767964638466018, -1.1369748112800822, -0.61095193263934844]
    q41: [0.28323433737681214, 0.19791105860173797, 2.4716211297004895e-17, 4.801618019747815e-20, 0, 0.024288330398062684]
    q42: [0.024288330398062684, 0.17351277660391715, 1.7641060967395035, 1.6428643600052426, 1.4580840943524529, 0.28323433737681214]
properties:
  dtheta_plus: 0.89009097125566827
  step_length: 0.5
  step_duration: 1.1706230846382495
  speed: 0.42712296260116206
  max_abs_torque: 40.235728843471698
  min_normal_force_mg: 0.73107808961060039
  max_friction_ratio: 0.49997607437361724
  swing_clearance_mid: 0.21145545741524596
  cost_of_transport: 0.22102122627326312
  torque_cost: 645.51173234236444
  zero_dynamics_eigenvalue: 0.57003359610709137
  impact_friction_ratio: 0.36767584161343647
  liftoff_velocity: 0.44071102703738257
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:38Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 645.508
  max_constraint_violation: 3.84958e-06
  feasible: true
  evaluations: 3453
  seconds: 0.610311
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -3.84958e-06
  constraint.eigenvalue: -0.329966
  constraint.phase_velocity: -1.26535
  constraint.torque_q31: -0.943045
  constraint.torque_q32: -0.928047
  constraint.torque_q41: -0.988099
  constraint.torque_q42: -0.962985
  constraint.normal_force: -0.531075
  constraint.friction+: -1.63724e-05
  constraint.friction-: -0.458274
  constraint.torso: -0.703741
  constraint.clearance: -0.104035
  constraint.clearance_mid: -3.22911
  constraint.swing_descent: -3.9422
  constraint.impact_friction+: -0.814374
  constraint.impact_friction-: -0.124195
  constraint.liftoff: -0.281333
  constraint.speed_min: -0.423776
