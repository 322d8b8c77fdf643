format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29869963201797117
  theta_minus: 0.3416237160163183
bezier:
  degree: 5
  coefficients:
    q31: [-0.73071772627758402, -0.70150121148824085, -0.33322853609608966, 0.14451851840981964, -0.051923246316111213, 0.058363762661873486]
    q32: [0.058363762661873486, 0.0054453488434686448, -0.15495265698451516, -0.48840563278648813, -1.0492193342619878, -0.73071772627758402]
    q41: [0.33920479458257546, 0.35186240428128596, 0, 1.7347234759768071e-18, 0, 0.041688512772239388]
    q42: [0.041688512772239388, 0.17589895194137706, 1.1378699886740795, 1.3121071317416402, 1.26283653984652, 0.33920479458257546]
properties:
  dtheta_plus: 0.96711044920236988
  step_length: 0.5
  step_duration: 0.9544505622101741
  speed: 0.52386160142456684
  max_abs_torque: 24.138519498836693
  min_normal_force_mg: 0.53327019878728998
  max_friction_ratio: 0.49999504747600837
  swing_clearance_mid: 0.12944677052565295
  cost_of_transport: 0.13358409366871626
  torque_cost: 315.84259947103152
  zero_dynamics_eigenvalue: 0.55212526873629253
  impact_friction_ratio: 0.44417305026035059
  liftoff_velocity: 0.44212925514077384
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:35Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 315.838
  max_constraint_violation: 9.19364e-06
  feasible: true
  evaluations: 3775
  seconds: 0.695553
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
  constraint.periodicity: -9.19364e-06
  constraint.eigenvalue: -0.347875
  constraint.phase_velocity: -4.0798
  constraint.torque_q31: -0.97414
  constraint.torque_q32: -0.975325
  constraint.torque_q41: -0.992611
  constraint.torque_q42: -0.985014
  constraint.normal_force: -0.333267
  constraint.friction+: -1.54737e-06
  constraint.friction-: -0.281209
  constraint.torso: -0.509551
  constraint.clearance: -0.0701554
  constraint.clearance_mid: -1.58894
  constraint.swing_descent: -3.70661
  constraint.impact_friction+: -0.862883
  constraint.impact_friction-: -0.0510204
  constraint.liftoff: -0.302778
  constraint.speed_min: -0.746273
