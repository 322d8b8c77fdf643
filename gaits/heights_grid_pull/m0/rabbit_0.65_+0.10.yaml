format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43878933476862181
  theta_minus: 0.46999262520723667
bezier:
  degree: 5
  coefficients:
    q31: [-1.2227231420557261, -2.3320920709165014, -0.29037801603890323, 0.32613589076001664, 0.73224963298712142, 0.22970372567947261]
    q32: [0.22970372567947261, -0.60151655568325979, 1.0823921353504449, -1.5, -1.0963811553154963, -1.2227231420557261]
    q41: [1.1223140768373556, 1.6957798064863678, 1.160637796988467e-23, 0.48694255795232061, 7.5247586348183236e-22, 0.035024261318675372]
    q42: [0.035024261318675372, 0.12391832313834114, 1.7999999160871243, 1.4904058214206137, 1.63078268468416, 1.1223140768373556]
properties:
  dtheta_plus: 0.70885156623356016
  step_length: 0.65000000000000013
  step_height: 0.10000000000000001
  step_duration: 1.2586276274986838
  speed: 0.516435509437981
  max_abs_torque: 87.50115832556078
  min_normal_force_mg: 0.6896138620566501
  max_friction_ratio: 0.40858240120974804
  swing_clearance_mid: 0.18029150388407772
  cost_of_transport: 0.61546210187694006
  torque_cost: 5178.7692168223148
  zero_dynamics_eigenvalue: 0.39159217348490116
  impact_friction_ratio: 0.06006752238872045
  liftoff_velocity: 0.082604806219659876
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5178.77
  max_constraint_violation: 4.18093e-06
  feasible: true
  evaluations: 2780
  seconds: 0.707967
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: 1.87002e-07
  constraint.eigenvalue: -0.508408
  constraint.phase_velocity: -3.36735
  constraint.torque_q31: -0.837208
  constraint.torque_q32: -0.892108
  constraint.torque_q41: -0.663058
  constraint.torque_q42: -0.984892
  constraint.normal_force: -0.489614
  constraint.friction+: -0.154419
  constraint.friction-: -0.116007
  constraint.torso: -2.52884e-07
  constraint.contact_pull: 4.18093e-06
  constraint.reach: -0.394201
  constraint.clearance: 1.14495e-07
  constraint.corner_current_back: -3.16598
  constraint.corner_target_near: -2.13385
  constraint.clearance_mid: -2.60583
  constraint.swing_descent: -12.5566
  constraint.touchdown_forward: -6.83897e-13
  constraint.impact_friction+: -0.439141
  constraint.impact_friction-: -0.55906
  constraint.liftoff: -0.080902
  constraint.speed_min: -0.721448
