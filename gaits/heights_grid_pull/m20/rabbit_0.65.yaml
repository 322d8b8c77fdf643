format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.41738313286583384
  theta_minus: 0.41978409345694484
bezier:
  degree: 5
  coefficients:
    q31: [-0.77928919353593051, -1.6223217006546211, -0.079380040852741446, 0.29745771075031546, 0.018051747273637477, 0.10344033529328228]
    q32: [0.10344033529328228, -0.51998515236353304, 0.23389039844402415, -0.98546907798557015, -0.81816746606823409, -0.77928919353593051]
    q41: [0.092432058478112172, 0.81406989305165844, 0, 6.8821426964411903e-21, 1.8634724839594607e-20, 0.0013074534652439663]
    q42: [0.0013074534652439663, 0.22900068666954984, 1.6447902561153702, 1.4955114897378519, 0, 0.092432058478112172]
properties:
  dtheta_plus: 0.65655249046167785
  step_length: 0.64999999999999991
  step_duration: 1.4755269235874613
  speed: 0.44052059614042782
  max_abs_torque: 76.854863682630096
  min_normal_force_mg: 1.0230808277729408
  max_friction_ratio: 0.49999998948569363
  swing_clearance_mid: 0.11200049181963018
  cost_of_transport: 0.2736955854549144
  torque_cost: 2743.8515273708467
  zero_dynamics_eigenvalue: 0.50715184186166806
  impact_friction_ratio: 0.36666068631607529
  liftoff_velocity: 0.3441809790516428
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2743.84
  max_constraint_violation: 4.12558e-06
  feasible: true
  evaluations: 3129
  seconds: 0.775002
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -3.03396e-06
  constraint.eigenvalue: -0.392848
  constraint.phase_velocity: -1.0534
  constraint.torque_q31: -0.742499
  constraint.torque_q32: -0.993404
  constraint.torque_q41: -0.98213
  constraint.torque_q42: -0.985837
  constraint.normal_force: -0.82308
  constraint.friction+: 3.9416e-07
  constraint.friction-: -0.353501
  constraint.torso: -0.148309
  constraint.contact_pull: 4.12558e-06
  constraint.reach: -0.4
  constraint.clearance: -0.180824
  constraint.clearance_mid: -1.24001
  constraint.swing_descent: -5.38842
  constraint.touchdown_forward: -9.66542e-09
  constraint.impact_friction+: -0.813689
  constraint.impact_friction-: -0.125189
  constraint.liftoff: -0.232147
  constraint.speed_min: -0.468464
