format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12525447686725935
  theta_minus: 0.65022233101195392
bezier:
  degree: 5
  coefficients:
    q31: [-0.077065415416727887, 0.15580466367880452, 0.057665684917191602, 0.35568872951280073, 0.32774296966196681, 0.38685581120382312]
    q32: [0.38685581120382312, 0.30945158251545329, -0.48780097342792561, -0.43890136384672168, -0.40050132039966502, -0.077065415416727887]
    q41: [0.1309792782489832, -0.081656660122221808, 9.6695544179264565e-18, 0.18424691412579999, 0.53300254925118973, 0.75409044076630782]
    q42: [0.75409044076630782, 1.0587153214933676, 1.8, 1.8, 1.2461269173021718, 0.1309792782489832]
properties:
  dtheta_plus: 1.0801699593325427
  step_length: 0.55000000000000016
  step_height: -0.20000000000000001
  step_duration: 0.60407269976093059
  speed: 0.91048643684389252
  max_abs_torque: 38.573629384076987
  min_normal_force_mg: 0.19882227425252991
  max_friction_ratio: 0.33694493016507227
  swing_clearance_mid: 0.24196966531247041
  cost_of_transport: 0.25128883645875394
  torque_cost: 201.94008401497433
  zero_dynamics_eigenvalue: 0.26921652038008814
  impact_friction_ratio: 0.21682376691749722
  liftoff_velocity: 0.71929325655618903
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.55 m, height -0.2 m, degree 5, started from rabbit_0.55_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 201.94
  max_constraint_violation: 6.46679e-06
  feasible: true
  evaluations: 648
  seconds: 0.161683
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -6.46679e-06
  constraint.eigenvalue: -0.630783
  constraint.phase_velocity: -17.2052
  constraint.torque_q31: -0.99492
  constraint.torque_q32: -0.987968
  constraint.torque_q41: -0.991754
  constraint.torque_q42: -0.93387
  constraint.normal_force: 4.27917e-06
  constraint.friction+: -0.0699449
  constraint.friction-: -0.111622
  constraint.torso: -0.810535
  constraint.clearance: -4.31451e-08
  constraint.corner_previous_front: -0.0142655
  constraint.corner_current_front: -3.84802
  constraint.clearance_mid: -3.83939
  constraint.swing_descent: -5.44194
  constraint.impact_friction+: -0.700546
  constraint.impact_friction-: -0.276746
  constraint.liftoff: -0.259163
  constraint.speed_min: -2.03497
