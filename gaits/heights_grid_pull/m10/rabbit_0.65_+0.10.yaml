format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.45965444377305742
  theta_minus: 0.44103682894456342
bezier:
  degree: 5
  coefficients:
    q31: [-1.3504071858773914, -2.0072617382825446, -0.87751770864683809, 0.87326930419445559, 0.17784602618435946, 0.048592147704573541]
    q32: [0.048592147704573541, -0.27018102710612912, 0.82864391578212804, -1.1517763992675794, -1.4999999999999996, -1.3504071858773914]
    q41: [1.0336501576146573, 1.7011730418931577, 0, 0.081520909950829376, 0.0012456040211181536, 0.037034035885969041]
    q42: [0.037034035885969041, 0.12613716203030551, 1.7999999999999998, 1.5419355399707879, 1.2557311121584964, 1.0336501576146573]
properties:
  dtheta_plus: 0.85510607241326142
  step_length: 0.65000000000000002
  step_height: 0.10000000000000001
  step_duration: 1.3822545420634718
  speed: 0.47024623918374703
  max_abs_torque: 134.49757185436897
  min_normal_force_mg: 0.75987219620610302
  max_friction_ratio: 0.48041990713239302
  swing_clearance_mid: 0.19770577853048391
  cost_of_transport: 0.59758905098107784
  torque_cost: 6967.4942754718049
  zero_dynamics_eigenvalue: 0.35980124253265683
  impact_friction_ratio: 0.094865883336933979
  liftoff_velocity: 0.076579571917890721
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.65 m, height 0.1 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6967.49
  max_constraint_violation: 5.40688e-06
  feasible: true
  evaluations: 4234
  seconds: 1.04632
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
  constraint.periodicity: -2.63033e-06
  constraint.eigenvalue: -0.540199
  constraint.phase_velocity: -2.41427
  constraint.torque_q31: -0.769554
  constraint.torque_q32: -0.736505
  constraint.torque_q41: -0.196015
  constraint.torque_q42: -0.963312
  constraint.normal_force: -0.559872
  constraint.friction+: -0.0214985
  constraint.friction-: -0.0386991
  constraint.torso: 5.40688e-06
  constraint.contact_pull: 3.55313e-06
  constraint.reach: -0.173672
  constraint.clearance: -3.33899e-08
  constraint.corner_current_back: -3.09266
  constraint.corner_target_near: -2.04869
  constraint.clearance_mid: -2.95412
  constraint.swing_descent: -10.2649
  constraint.touchdown_forward: -3.1126
  constraint.impact_friction+: -0.403323
  constraint.impact_friction-: -0.592207
  constraint.liftoff: -0.0598787
  constraint.speed_min: -0.56753
