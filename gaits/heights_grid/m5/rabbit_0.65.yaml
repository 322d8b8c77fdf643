format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40590935510561932
  theta_minus: 0.43814562367506749
bezier:
  degree: 5
  coefficients:
    q31: [-1.1053901265250015, -1.3783875866430573, -0.50792866263618031, 0.22019543458357221, -0.37897954015973917, -0.13307134136494359]
    q32: [-0.13307134136494359, -0.18417935986705947, 0.033796788148409924, -0.25369779619419841, -1.4719641387992242, -1.1053901265250015]
    q41: [0.35272239440953174, 0.7156996506328317, 2.3161057151484775e-23, 6.1045929206413442e-22, 0.23645827072112868, 0.096194781650789485]
    q42: [0.096194781650789485, -0.035461757921945336, 1.0304942648402169, 1.2451366684441418, 1.3882595316768371, 0.35272239440953174]
properties:
  dtheta_plus: 0.9862032399997136
  step_length: 0.6499999999999998
  step_duration: 1.1584239155090916
  speed: 0.56110720030701788
  max_abs_torque: 69.712917689002524
  min_normal_force_mg: 0.41247820953798592
  max_friction_ratio: 0.50000000304297354
  swing_clearance_mid: 0.15136239040310612
  cost_of_transport: 0.19923428693907608
  torque_cost: 1088.2814385542933
  zero_dynamics_eigenvalue: 0.42658142823972395
  impact_friction_ratio: 0.50000000000479028
  liftoff_velocity: 0.44055181744364585
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1088.28
  max_constraint_violation: 1.24445e-06
  feasible: true
  evaluations: 2873
  seconds: 0.679232
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -1.24445e-06
  constraint.eigenvalue: -0.473419
  constraint.phase_velocity: -3.7968
  constraint.torque_q31: -0.889799
  constraint.torque_q32: -0.784004
  constraint.torque_q41: -0.993107
  constraint.torque_q42: -0.992385
  constraint.normal_force: -0.212478
  constraint.friction+: -6.87764e-09
  constraint.friction-: -0.298915
  constraint.torso: -2.25375e-13
  constraint.clearance: -0.119911
  constraint.clearance_mid: -2.02725
  constraint.swing_descent: -3.28704
  constraint.impact_friction+: -0.894427
  constraint.impact_friction-: 4.28456e-12
  constraint.liftoff: -0.235224
  constraint.speed_min: -0.870369
