format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.063225068986539901
  theta_minus: 0.46477091934052533
bezier:
  degree: 5
  coefficients:
    q31: [0.02474704084405388, 0.1961339699310678, 0.12400778645702813, 0.31880689954736596, 0.11905662156956884, 0.021707620345548212]
    q32: [0.021707620345548212, -0.12141987891070963, -0.40572454520174944, -0.2111605069856573, -0.18276877395009342, 0.02474704084405388]
    q41: [0.10214183910399124, -0.17581841409190133, 1.9796903674064261e-17, 0.36119996143340738, 0.84381026405327331, 1.1642126567551327]
    q42: [1.1642126567551327, 1.4923521823298214, 1.7969428828136027, 1.8, 1.0926125848049033, 0.10214183910399124]
properties:
  dtheta_plus: 0.63405832781483684
  step_length: 0.34999999999999992
  step_height: -0.20000000000000001
  step_duration: 0.56532594014769233
  speed: 0.61911187006306811
  max_abs_torque: 35.923555931660914
  min_normal_force_mg: 0.19843526938661407
  max_friction_ratio: 0.24497260777054544
  swing_clearance_mid: 0.26201783719388755
  cost_of_transport: 0.47413981929781418
  torque_cost: 437.21200314238911
  zero_dynamics_eigenvalue: 0.27506052841596706
  impact_friction_ratio: 0.12789616451853178
  liftoff_velocity: 0.62264322928145255
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 437.211
  max_constraint_violation: 8.33849e-06
  feasible: true
  evaluations: 5426
  seconds: 0.921077
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -2.7117e-06
  constraint.eigenvalue: -0.624939
  constraint.phase_velocity: -7.68094
  constraint.torque_q31: -0.990948
  constraint.torque_q32: -0.993017
  constraint.torque_q41: -0.98468
  constraint.torque_q42: -0.942644
  constraint.normal_force: 8.33849e-06
  constraint.friction+: -0.107663
  constraint.friction-: -0.0510036
  constraint.torso: -0.717319
  constraint.clearance: -1.1948e-06
  constraint.corner_previous_front: -0.237375
  constraint.corner_current_front: -2.4694
  constraint.clearance_mid: -4.24036
  constraint.swing_descent: -8.70026
  constraint.impact_friction+: -0.622823
  constraint.impact_friction-: -0.369097
  constraint.liftoff: -0.305756
  constraint.speed_min: -1.06371
