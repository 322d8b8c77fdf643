format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40479985376751115
  theta_minus: 0.30172671437718446
bezier:
  degree: 5
  coefficients:
    q31: [-1.2680932664792153, -1.9281159557903835, -0.44961543234675455, -0.89802270396919981, 0.46330376552649477, -0.027600724758425232]
    q32: [-0.027600724758425232, -0.65485919516533497, 1.3462518916893411, -0.73199488169188043, -1.5, -1.2680932664792153]
    q41: [1.1710935185972196, 1.3916553305469823, 7.9272225936288798e-11, 2.8107828898924119e-10, 3.9055900218029883e-10, 0.10316157144503067]
    q42: [0.10316157144503067, 0.23615952386486766, 1.7999999999414209, 1.7999999998284049, 1.7999999999138336, 1.1710935185972196]
properties:
  dtheta_plus: 0
  step_length: 0.5
  step_height: 0.14999999999999999
  step_duration: 706526.56814469781
  speed: 7.0768747071037137e-07
  max_abs_torque: 55.114086551120764
  min_normal_force_mg: 0.79675377485706855
  max_friction_ratio: 0.36150902441599869
  swing_clearance_mid: 0.50731247289953896
  cost_of_transport: 0.65854248683135119
  torque_cost: 2521829977.0278134
  zero_dynamics_eigenvalue: 0.43667860186564894
  impact_friction_ratio: 0.25707386927912901
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.70111e+08
  max_constraint_violation: 3.96853
  feasible: false
  evaluations: 1216
  seconds: 0.254113
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.15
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
  constraint.periodicity: -0.5709
  constraint.eigenvalue: -0.463321
  constraint.phase_velocity: 3.96853
  constraint.torque_q31: -0.716186
  constraint.torque_q32: -0.420056
  constraint.torque_q41: 0.00126633
  constraint.torque_q42: -0.914929
  constraint.normal_force: -0.538963
  constraint.friction+: -0.234776
  constraint.friction-: 0.0655217
  constraint.torso: 0.0203233
  constraint.contact_pull: 0.00269505
  constraint.reach: -0.302591
  constraint.clearance: 0.0591248
  constraint.corner_current_back: -4.81433
  constraint.corner_target_near: -0.972847
  constraint.clearance_mid: -9.14625
  constraint.swing_descent: -19.8172
  constraint.touchdown_forward: -10.1434
  constraint.impact_friction+: -0.235276
  constraint.impact_friction-: -0.733233
  constraint.liftoff: -0.161571
  constraint.speed_min: 0.999989
