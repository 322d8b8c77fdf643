format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29461128401477177
  theta_minus: 0.53850017315777809
bezier:
  degree: 5
  coefficients:
    q31: [-0.12999164404353905, -0.43869693810517485, 0.073298618745258337, 0.74713453716304989, 0.3075938733697452, 0.24856419982097575]
    q32: [0.24856419982097575, -0.12245513421542634, -0.53740553046102069, -0.41013509070664711, -0.07867808835386926, -0.12999164404353905]
    q41: [0.010043967822858765, -0.021433145112356094, 0, 0.29538901946230678, 0.80005179703915585, 0.9191551944389289]
    q42: [0.9191551944389289, 0.92277986178155547, 1.8, 1.6721407023388322, 1.3870164511289168e-20, 0.010043967822858765]
properties:
  dtheta_plus: 0.70624184733505224
  step_length: 0.60000000000000009
  step_height: -0.14999999999999999
  step_duration: 1.4896971529398289
  speed: 0.40276642726740514
  max_abs_torque: 71.323926665128553
  min_normal_force_mg: 0.92910624091269145
  max_friction_ratio: 0.49999884399624456
  swing_clearance_mid: 0.1427889121961014
  cost_of_transport: 0.2961332275884252
  torque_cost: 2822.4717542035783
  zero_dynamics_eigenvalue: 0.49769952900153414
  impact_friction_ratio: 0.27674513191666189
  liftoff_velocity: 0.35657554569215488
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2822.47
  max_constraint_violation: 7.24571e-06
  feasible: true
  evaluations: 4029
  seconds: 1.01197
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.15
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
  constraint.periodicity: 1.51176e-07
  constraint.eigenvalue: -0.4023
  constraint.phase_velocity: -0.372037
  constraint.torque_q31: -0.888463
  constraint.torque_q32: -0.994268
  constraint.torque_q41: -0.775316
  constraint.torque_q42: -0.984072
  constraint.normal_force: -0.729259
  constraint.friction+: -1.20335e-06
  constraint.friction-: -0.382705
  constraint.torso: -0.403244
  constraint.contact_pull: 7.24571e-06
  constraint.reach: -0.4
  constraint.clearance: 1.02306e-07
  constraint.corner_previous_front: 1.51158e-06
  constraint.corner_current_front: -2.61826
  constraint.clearance_mid: -1.85578
  constraint.swing_descent: -5.43499
  constraint.touchdown_forward: -8.59722e-08
  constraint.impact_friction+: -0.748607
  constraint.impact_friction-: -0.215167
  constraint.liftoff: -0.210493
  constraint.speed_min: -0.342551
