format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30473858353937827
  theta_minus: 0.33408429621178098
bezier:
  degree: 5
  coefficients:
    q31: [-0.62779128632520453, -0.54750742934037888, -0.15164236337796785, 0.17112306953330378, -0.039078183556384538, 0.13808468373509533]
    q32: [0.13808468373509533, 0.092040115651975493, -0.0057478452277836267, -0.239143553109843, -1.0884297615224454, -0.62779128632520453]
    q41: [0.27934513675834005, 0.21130812414201094, 8.337980574534519e-22, 8.7350272685599722e-22, 5.2939559203393771e-23, 0.025238956140058801]
    q42: [0.025238956140058801, 0.16525084268688667, 1.5443784027747645, 0.79682929700745342, 1.388910867958115, 0.27934513675834005]
properties:
  dtheta_plus: 0.89298669426610022
  step_length: 0.50000000000000011
  step_duration: 1.1388705644129369
  speed: 0.43903145416506512
  max_abs_torque: 43.189007046979604
  min_normal_force_mg: 0.62661462335616258
  max_friction_ratio: 0.49998730011225173
  swing_clearance_mid: 0.13468883787676328
  cost_of_transport: 0.18690601419371383
  torque_cost: 561.23808572720588
  zero_dynamics_eigenvalue: 0.57913231430825907
  impact_friction_ratio: 0.39894634590090194
  liftoff_velocity: 0.43553071779055452
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.5 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 561.236
  max_constraint_violation: 1.85156e-06
  feasible: true
  evaluations: 3079
  seconds: 0.721067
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
  constraint.periodicity: -1.85156e-06
  constraint.eigenvalue: -0.320868
  constraint.phase_velocity: -1.65804
  constraint.torque_q31: -0.955208
  constraint.torque_q32: -0.917098
  constraint.torque_q41: -0.990542
  constraint.torque_q42: -0.939282
  constraint.normal_force: -0.426613
  constraint.friction+: -7.48056e-06
  constraint.friction-: -0.406311
  constraint.torso: -0.66414
  constraint.clearance: -0.082894
  constraint.clearance_mid: -1.69378
  constraint.swing_descent: -3.34049
  constraint.impact_friction+: -0.834954
  constraint.impact_friction-: -0.09386
  constraint.liftoff: -0.288969
  constraint.speed_min: -0.463455
